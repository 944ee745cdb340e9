# The A2C-family slice of tuned.yaml (same cells, same settings): A2C and IV-A2C on the four scenarios x 3
# seeds, run first so that the IV-A2C vs A2C comparison (the paper's main claim) has 3 seeds everywhere. Its
# cells export to the same folder as tuned.yaml's, so the full grid skips them afterwards. Pinned build
# cba4053 like the rest of the grid (IVRL_BIN=DIR with that build's tools, which
# `docs/experiments/pinned-tools.sh cba4053 DIR` builds):
#   $IVRL_BIN/ivrl-sweep docs/experiments/paper-rerun/tuned-a2c-family.yaml --root runs/paper-rerun/tuned-a2c \
#     --export docs/results/runs/tuned
algos: [a2c, iv-a2c]
envs: [defend_the_center, defend_the_line, deadly_corridor, arena]
seeds: [1, 2, 3]
steps: 1000000
set: ["eval_episodes=50"]
