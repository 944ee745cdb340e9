#!/usr/bin/env bash
# shellcheck disable=SC2086  # $OLD and $extra are flag lists, split on purpose
# Issue 13 learning comparison: the DQN family on defend_the_center, 500k agent steps, 3 seeds, greedy
# evaluation over 50 episodes. Run from the repository root after scripts/setup.sh release:
#   docs/experiments/dqn-vector-envs/grid.sh            (rerun resumes; finished cells are skipped)
# "new" = the tuned preset (8 envs, light CNN + 256 trunk, replay ratio 1/16, epsilon over the first 2%);
# "old" = the tuned preset as of
# bd36ebb (1 env, Nature CNN, 512-unit heads, an update every 4 steps), as overrides. Rerun resumes.
cd "$(dirname "$0")/../../.." || exit 2
T=${IVRL_TRAIN:-build/release/tools/ivrl-train}
ROOT=${IVRL_GRID_ROOT:-runs/dqn-vector-envs-eps0.02}  # run directories (checkpoints removed when a cell finishes)
OUT=docs/experiments/dqn-vector-envs/epsilon-0.02    # the small outputs of each finished cell, committed
mkdir -p $ROOT $OUT
OLD="--num-envs 1 --set dqn.epsilon_fraction=0.1 --set torch_threads=1 --set dqn.cnn=nature --set dqn.trunk_fc=0 --set dqn.hidden=512 --set dqn.train_freq=4 --set dqn.batch_size=32 --set dqn.lr=0.0001"
cell() {  # kind algo seed
  local kind=$1 algo=$2 seed=$3 dir=$ROOT/$1-$2-s$3
  [ -f $dir/eval.json ] || [ -f $OUT/$1-$2-s$3/eval.json ] && return 0
  local extra=""; [ $kind = old ] && extra=$OLD
  echo "$(date +%T) start $kind $algo $seed"
  $T --algo $algo --env defend_the_center --steps 500000 --seed $seed --run-dir $dir --set eval_episodes=50 $extra >> $dir.log 2>&1
  local rc=$?
  echo "$(date +%T) end $kind $algo $seed rc=$rc"
  if [ -f $dir/eval.json ]; then
    mkdir -p $OUT/$kind-$algo-s$seed
    cp $dir/progress.csv $dir/eval.json $dir/config.yaml $OUT/$kind-$algo-s$seed/
    rm -rf $dir/checkpoints
  fi
}
for s in 1 2 3; do for a in iv-dqn dqn; do cell new $a $s; done; done
for s in 1 2 3; do for a in double-dqn dueling-dqn; do cell new $a $s; done; done
for s in 1 2 3; do for a in iv-dqn dqn double-dqn dueling-dqn; do cell old $a $s; done; done
