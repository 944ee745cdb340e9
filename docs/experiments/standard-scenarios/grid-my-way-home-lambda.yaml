# my_way_home with GAE lambda 0.99 instead of the preset's 0.95 (and gamma 0.995, the best 1M-step try:
# grid-my-way-home-gamma.yaml). The critic explains little of the return there (explained variance near 0 or
# below through most of that run), and with lambda 0.95 an advantage leans on it after ~20 agent steps; with
# 0.99 the 128-step rollouts' own returns carry the vest's +1 back over ~100 steps. Same budget and preset
# otherwise.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-lambda.yaml \
#     --root runs/standard-scenarios-my-way-home-lambda \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-lambda
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995", "ac.gae_lambda=0.99"]
