#!/usr/bin/env bash
# Data-parallel scaling on this machine (issue 16): tuned PPO on Defend the Center as 1 process vs 2 ranks
# (ivrl-train --nproc 2, env and torch threads per rank halved), each configuration run REPEATS times,
# interleaved. Reports agent steps/s as the median of each run's progress rows without the first and the
# last (progress.csv counts all ranks' steps and sums their rates), and where rank 0's update time went
# (eval.json: update_seconds, gradient_allreduce_seconds).
#   docs/experiments/distributed-scaling/run.sh [OUT_DIR]   (IVRL_BIN: the tools, default build/release/tools)
set -euo pipefail
cd "$(dirname "$0")/../../.."
bin="${IVRL_BIN:-build/release/tools}"
out="${1:-/tmp/ivrl-scaling}"
repeats="${REPEATS:-2}"
steps="${STEPS:-61440}"  # agent steps in all: 60 updates of 8 envs x 128 steps for one process
common=(--algo ppo --env defend_the_center --seed 1 --set log_interval=4096 --set eval_interval=0
        --set eval_episodes=0 --set checkpoint_interval=1000000)
declare -A config=(
  [1rank-8envs]="--steps $steps"
  [2ranks-8envs]="--nproc 2 --steps $((steps / 2)) --set env_threads=1 --set torch_threads=1"
  [2ranks-4envs]="--nproc 2 --steps $((steps / 2)) --set num_envs=4 --set env_threads=1 --set torch_threads=1"
)
names=(1rank-8envs 2ranks-8envs 2ranks-4envs)
mkdir -p "$out"
for ((r = 1; r <= repeats; r++)); do
  for name in "${names[@]}"; do
    dir="$out/$name-r$r"
    [[ -f "$dir/eval.json" ]] && continue
    rm -rf "$dir"
    # shellcheck disable=SC2086  # the configuration's flags are words
    "$bin/ivrl-train" "${common[@]}" ${config[$name]} --run-dir "$dir" >"$out/$name-r$r.log" 2>&1
  done
done

median() { sort -g | awk '{v[NR]=$1} END {if (NR == 0) print "nan"; else if (NR % 2) print v[(NR+1)/2]; else print (v[NR/2]+v[NR/2+1])/2}'; }
printf '%-14s %8s %12s %9s %12s\n' config "steps/s" "per run" "update s" "allreduce s"
for name in "${names[@]}"; do
  rates=()
  for ((r = 1; r <= repeats; r++)); do
    csv="$out/$name-r$r/progress.csv"
    col=$(head -1 "$csv" | tr ',' '\n' | grep -nx agent_steps_per_s | cut -d: -f1)
    rates+=("$(tail -n +2 "$csv" | sed '1d;$d' | cut -d, -f"$col" | median)")
  done
  eval="$out/$name-r1/eval.json"
  update=$(grep -o '"update_seconds": [0-9.e+-]*' "$eval" | cut -d' ' -f2 || true)
  allreduce=$(grep -o '"gradient_allreduce_seconds": [0-9.e+-]*' "$eval" | cut -d' ' -f2 || true)
  printf '%-14s %8.0f %12s %9.1f %12.1f\n' "$name" "$(printf '%s\n' "${rates[@]}" | median)" \
    "$(IFS=/; echo "${rates[*]%.*}")" "${update:-0}" "${allreduce:-0}"
done
