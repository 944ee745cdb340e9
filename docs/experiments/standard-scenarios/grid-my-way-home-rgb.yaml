# my_way_home in colour: does telling the rooms apart by their wall colours unstick the greedy policy at 1M
# steps? Every 1M-step try so far (README, Environments) saw 84x84 gray frames, where the greedy policy gets
# stuck (four stacked frames do not say where in the maze the agent is, and a corner looks like other
# corners); each room keeps a texture of its own, and in colour those differ far more than in gray. The best
# 1M-step settings otherwise (grid-my-way-home-lambda.yaml: gamma 0.995, GAE lambda 0.99; greedy 0.038, vest
# 22%, random play's level). Started 2026-12-21 with build 89f951e (the lambda run's); a rerun resumes.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-rgb.yaml \
#     --root runs/standard-scenarios-my-way-home-rgb \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-rgb
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995", "ac.gae_lambda=0.99", "env.game.format=rgb"]
