#!/usr/bin/env bash
# The README's main-job command: set up (install, configure, build), then train IV-A2C on the built-in
# Defend the Center (tuned preset: 160x120 gray, frame skip 4, 84x84 x4, 16 envs) for IVRL_STEPS agent steps
# (default 300000, about 2 minutes of training on 2 cores) and say where the results are. Extra arguments go
# to ivrl-train, e.g. scripts/main.sh --run-dir runs/mine (or --steps N instead of IVRL_STEPS). Rerunning it
# resumes (or re-evaluates) the run.
set -euo pipefail
cd "$(dirname "$0")/.."
IVRL_BUILD_TESTS=OFF scripts/setup.sh release  # the tools only: the test suites are the test command's
steps=(--steps "${IVRL_STEPS:-300000}")
for arg in "$@"; do
  [[ $arg == --steps || $arg == --steps=* ]] && steps=()  # given: ivrl-train takes it once
done
exec build/release/tools/ivrl-train --algo iv-a2c --env defend_the_center "${steps[@]}" "$@"
