#!/usr/bin/env bash
# The paper re-run (issue 14): runs whatever of the grids has not finished (each finished run's small outputs
# are exported to docs/results/runs/GRID/ENV/ALGO/seedS/ to be committed; runs already there are not run
# again, on any machine), then regenerates docs/results/GRID/report.md and its figures from those outputs.
#   docs/experiments/paper-rerun/run.sh [--report-only] [GRID...]    (GRID: tuned, paper; default both)
# Run from anywhere after scripts/setup.sh release. Interrupt with Ctrl-C; rerun resumes.
# The tuned grid runs on its pinned build only (its cells must stay comparable): build it with
# `docs/experiments/pinned-tools.sh cba4053 DIR`, then `IVRL_BIN=DIR run.sh tuned`. The paper grid runs on any.
set -uo pipefail
[[ -n ${IVRL_BIN:-} ]] && IVRL_BIN=$(realpath -m -- "$IVRL_BIN")  # relative to the caller's directory
cd "$(dirname "$0")/../../.." || exit 2
bin=${IVRL_BIN:-build/release/tools}
root=${IVRL_RERUN_ROOT:-runs/paper-rerun}
report_only=0
grids=()
for arg in "$@"; do
  case $arg in
    --report-only) report_only=1 ;;
    tuned | paper) grids+=("$arg") ;;
    *) echo "run.sh: unknown argument '$arg'; use --report-only and/or tuned, paper" >&2; exit 2 ;;
  esac
done
[[ ${#grids[@]} -eq 0 ]] && grids=(tuned paper)
if [[ $report_only -eq 0 && -z ${IVRL_BIN:-} && " ${grids[*]} " == *" tuned "* ]]; then
  echo "run.sh: the tuned grid runs on its pinned build; build it with 'docs/experiments/pinned-tools.sh" \
    "cba4053 DIR', then rerun as 'IVRL_BIN=DIR $0 tuned' (or name only 'paper')" >&2
  exit 2
fi
status=0
for grid in "${grids[@]}"; do
  if [[ $report_only -eq 0 ]]; then
    sweep_status=0
    "$bin/ivrl-sweep" "docs/experiments/paper-rerun/$grid.yaml" --root "$root/$grid" \
      --export "docs/results/runs/$grid" || sweep_status=$?
    # 130: interrupted; 2: the grid or a run directory was refused before anything ran. Either stops here;
    # 1 (some cells failed) still regenerates the report from the cells that finished.
    [[ $sweep_status -eq 130 || $sweep_status -eq 2 ]] && exit "$sweep_status"
    [[ $sweep_status -ne 0 ]] && status=$sweep_status
  fi
  if [[ -d docs/results/runs/$grid ]]; then
    "$bin/ivrl-report" "docs/results/runs/$grid" --out "docs/results/$grid" || status=$?
  fi
done
exit "$status"
