# my_way_home with 3x the default budget: does the greedy policy stop getting stuck given more steps? The
# best 1M-step try greedily (grid-my-way-home-lambda.yaml: gamma 0.995, GAE lambda 0.99, the scenario's five
# buttons) scores 0.038 greedy (vest 22%, random play's level) and 0.269 sampled (vest 43%, 200 episodes);
# with lambda 0.95 (grid-my-way-home-gamma.yaml) greedy was -0.209 (it holds MOVE_FORWARD+MOVE_RIGHT into a
# corner until the timeout). The lambda run's settings, 3M agent steps (~65 min alone on this 2-core machine;
# 1M took 1,306 s). Started 2026-12-21 with build 89f951e (the lambda run's); a rerun resumes.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-3m.yaml \
#     --root runs/standard-scenarios-my-way-home-3m \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-3m
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 3000000
set: ["eval_episodes=50", "ac.gamma=0.995", "ac.gae_lambda=0.99"]
