#!/usr/bin/env bash
# The README's main-job command: set up (install, configure, build), then train IV-DQN on the built-in
# Defend the Center for a short budget (IVRL_STEPS, default 20000 agent steps, about 5 minutes on 2 cores)
# and say where the results are. Extra arguments go to ivrl-train, e.g. scripts/main.sh --run-dir runs/mine
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh release
exec build/release/tools/ivrl-train --algo iv-dqn --env defend_the_center --steps "${IVRL_STEPS:-20000}" "$@"
