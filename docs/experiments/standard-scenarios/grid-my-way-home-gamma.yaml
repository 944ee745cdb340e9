# my_way_home (env_reward unscaled) with a longer horizon: ac.gamma 0.995 instead of the tuned 0.99 (the vest
# is ~450 agent steps from most starts: 0.99^450 = 0.01, 0.995^450 = 0.10). Same budget and preset otherwise.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-gamma.yaml \
#     --root runs/standard-scenarios-my-way-home-gamma \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-gamma
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995"]
