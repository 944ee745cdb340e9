#!/usr/bin/env bash
# The README's test command: set up (install, configure, build), then run every test in the release
# build, fuzz every reader of untrusted input for a few seconds each (the clang `fuzz` preset, tests/fuzz/;
# IVRL_SKIP_FUZZ=1 skips it), and run the tests again under AddressSanitizer + UBSan (IVRL_SKIP_ASAN=1
# skips that). The learning tests (DqnLearning.*, ActorCriticLearning.*, NeedsLearning.*,
# RecurrentLearning.*) run in the release pass only: they check learning, and their code paths are covered
# under the sanitizers by the unit tests (the asan build leaves them out: ivrl_add_learning_test).
# Each pass says how long it took, so growth shows in the CI log.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
skipping() { echo "test.sh: SKIPPING the $1 pass ($2=1)" >&2; }
took() { echo "test.sh: the $1 pass took $((SECONDS - $2)) s (${SECONDS} s in all)"; }

start=$SECONDS
IVRL_BUILD_TESTS=ON scripts/setup.sh release
ctest --preset release -j "$jobs"
took release "$start"

if [[ "${IVRL_SKIP_FUZZ:-0}" != "1" ]]; then
  start=$SECONDS
  scripts/setup.sh fuzz
  ctest --preset fuzz -j "$jobs"
  took fuzz "$start"
else
  skipping fuzz IVRL_SKIP_FUZZ
fi

if [[ "${IVRL_SKIP_ASAN:-0}" != "1" ]]; then
  start=$SECONDS
  IVRL_BUILD_TESTS=ON scripts/setup.sh asan
  ctest --preset asan -j "$jobs" -E '(Dqn|ActorCritic|Needs|Recurrent)Learning\.'
  took asan "$start"
else
  skipping asan IVRL_SKIP_ASAN
fi
