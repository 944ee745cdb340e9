# my_way_home with GAE lambda 0.99 instead of the preset's 0.95 (and gamma 0.995, the best 1M-step try:
# grid-my-way-home-gamma.yaml). The critic explains little of the return there (explained variance near 0 or
# below through most of that run), and with lambda 0.95 an advantage leans on it after ~20 agent steps; with
# 0.99 the 128-step rollouts' own returns carry the vest's +1 back over ~100 steps. Same budget and preset
# otherwise.
# Result (build 89f951e, runs-my-way-home-lambda/): no change. Greedy 0.038 ± 0.466 over the run's 50 episodes
# (vest 22%), and -0.010 ± 0.434 (vest 17.5%) over 200 (ivrl-eval --checkpoint .../checkpoints/latest
# --episodes 200, seed 0: eval-greedy-200.json): random play's level (0.028 ± 0.461, 21%). Sampled
# (--actions sample, 200 episodes: eval-sampled.json) 0.269 ± 0.552, vest 43%, as with lambda 0.95 (0.273,
# 44%). The entropy ended at 3.13 of ln 32 = 3.47 (near uniform again), explained variance near 0.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-lambda.yaml \
#     --root runs/standard-scenarios-my-way-home-lambda \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-lambda
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995", "ac.gae_lambda=0.99"]
