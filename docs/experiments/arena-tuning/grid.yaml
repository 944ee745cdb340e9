# Tuning the A2C family on the Arena (issue 14): the Defend the Center preset's A2C stays at a random
# policy's score there (3.6-4.0 at 300k-720k steps vs random 3.84), its policy entropy still ln 128 = 4.85:
# uniform over the 128 actions. One seed per candidate at the default
# budget, greedy over 50 episodes; the base candidate is the tuned grid's own cell (tuned.yaml).
# Results (pinned build cba4053, greedy over 50 episodes; random play 3.84): base 4.34, ent_coef 0.001 3.48,
# n_steps 20 6.48 (the argmax of a still-uniform policy), gamma 0.995 2.56 (2026-12-21). In every one the
# policy's entropy stays at ln 128 = 4.85: none learns.
# Its cells run on the pinned build (HEAD's sweep refuses them: its actor-critic presets differ):
#   docs/experiments/pinned-tools.sh cba4053 bin-cba4053
#   bin-cba4053/ivrl-sweep docs/experiments/arena-tuning/grid.yaml --root runs/arena-tuning \
#     --export docs/experiments/arena-tuning/runs
#   build/release/tools/ivrl-report docs/experiments/arena-tuning/runs --out docs/experiments/arena-tuning/report
algos: [a2c]
envs: [arena]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50"]
variants:
  ent0.001: ["ac.ent_coef=0.001"]      # less pull towards the uniform policy
  nsteps20: ["ac.n_steps=20"]          # longer returns: a kill is often more than 5 steps after the aim
  gamma0.995: ["ac.gamma=0.995"]       # a longer horizon (episodes run up to 1,050 agent steps)
