# The DQN-family slice of tuned.yaml (same cells, same settings): DQN, IV-DQN, Double and Dueling DQN on the
# four scenarios x 3 seeds at 1M agent steps (the Defend the Center 3-seed results at 500k are issue 13's,
# docs/experiments/dqn-vector-envs/nstep3). Run after the PPO-family slice (tuned-ppo-family.yaml); its cells
# export to the same folder as tuned.yaml's, so the full grid skips them afterwards. Pinned build cba4053 like
# the rest of the grid (IVRL_BIN=DIR: `docs/experiments/pinned-tools.sh cba4053 DIR`; its DQN-family preset
# is today's: 8 envs, light CNN, 3-step returns); one scenario's
# 12 cells at a time, ~1,100 agent steps/s alone (2 threads) or about twice ~600 with --jobs 2: ~30 min per
# pair, ~3 hours per scenario, ~12 hours for the 48:
#   $IVRL_BIN/ivrl-sweep docs/experiments/paper-rerun/tuned-dqn-family.yaml --root runs/paper-rerun/tuned-dqn \
#     --export docs/results/runs/tuned --jobs 2
# A rerun resumes (a stopped cell from its checkpoint; exported cells are skipped).
algos: [dqn, iv-dqn, double-dqn, dueling-dqn]
envs: [defend_the_center, defend_the_line, deadly_corridor, arena]
seeds: [1, 2, 3]
steps: 1000000
set: ["eval_episodes=50"]
