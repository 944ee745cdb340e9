#!/usr/bin/env bash
# The README's test command: set up (install, configure, build), then run every test in the release
# build and again under AddressSanitizer + UBSan (IVRL_SKIP_ASAN=1 skips the second pass). The learning
# tests (DqnLearning.*, ActorCriticLearning.*) run in the release pass only: they check learning, take minutes, and their code
# paths are covered under the sanitizers by the unit tests.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

scripts/setup.sh release
ctest --preset release -j "$jobs"

if [[ "${IVRL_SKIP_ASAN:-0}" != "1" ]]; then
  scripts/setup.sh asan
  ctest --preset asan -j "$jobs" -E '(Dqn|ActorCritic)Learning\.'
fi
