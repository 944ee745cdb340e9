# my_way_home with 3x the default budget: does the greedy policy stop getting stuck given more steps? The
# best 1M-step try (grid-my-way-home-gamma.yaml: gamma 0.995, the scenario's five buttons) scores 0.273 sampled
# (vest 44%) but -0.209 greedy (it holds MOVE_FORWARD+MOVE_RIGHT into a corner until the timeout). Same
# settings, 3M agent steps (~55-70 min alone on this 2-core machine). Not run yet (queued 2026-12-17, lost to
# a machine restart; the 2026-12-20 sitting ran the entropy-annealing and GAE-lambda tries instead, both at
# random play's level greedy). A rerun resumes.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-3m.yaml \
#     --root runs/standard-scenarios-my-way-home-3m \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-3m
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 3000000
set: ["eval_episodes=50", "ac.gamma=0.995"]
