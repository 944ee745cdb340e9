# The PPO-family slice of tuned.yaml (same cells, same settings): PPO and IV-PPO on the four scenarios x 3
# seeds, the first test of IV-PPO against PPO (the paper has no IV-PPO). Run after the A2C-family slice
# (tuned-a2c-family.yaml, finished); its cells export to the same folder as tuned.yaml's, so the full grid
# skips them afterwards. Pinned build cba4053 like the rest of the grid (IVRL_BIN=DIR with that build's tools,
# which `docs/experiments/pinned-tools.sh cba4053 DIR` builds;
# ~15 min per cell alone on this 2-core machine, ~6 hours for the 24):
#   $IVRL_BIN/ivrl-sweep docs/experiments/paper-rerun/tuned-ppo-family.yaml --root runs/paper-rerun/tuned-ppo \
#     --export docs/results/runs/tuned
# A rerun resumes (a stopped cell from its checkpoint; exported cells are skipped).
algos: [ppo, iv-ppo]
envs: [defend_the_center, defend_the_line, deadly_corridor, arena]
seeds: [1, 2, 3]
steps: 1000000
set: ["eval_episodes=50"]
