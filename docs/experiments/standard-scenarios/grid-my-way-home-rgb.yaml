# my_way_home in colour: does telling the rooms apart by their wall colours unstick the greedy policy at 1M
# steps? Every 1M-step try so far (README, Environments) saw 84x84 gray frames, where the greedy policy gets
# stuck (four stacked frames do not say where in the maze the agent is, and a corner looks like other
# corners); each room keeps a texture of its own, and in colour those differ far more than in gray. The best
# 1M-step settings otherwise (grid-my-way-home-lambda.yaml: gamma 0.995, GAE lambda 0.99; greedy 0.038, vest
# 22%, random play's level). Run 2026-12-21 with a build of b85380e, whose training code is 89f951e's (the
# lambda run's; since then only the GRU option, off here, a bit-identical resize and I/O); a rerun resumes.
# Reached (runs-my-way-home-rgb/): greedy -0.209, the vest in 0 of 50 episodes (each runs to the timeout);
# sampled (ivrl-eval --actions sample --episodes 200 --seed 0, eval-sampled.json) 0.239 +- 0.549, vest 40%.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-rgb.yaml \
#     --root runs/standard-scenarios-my-way-home-rgb \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-rgb
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995", "ac.gae_lambda=0.99", "env.game.format=rgb"]
