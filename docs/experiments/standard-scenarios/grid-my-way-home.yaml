# my_way_home again after its env_reward utility became unscaled (it was the scenario reward / 400, which made
# the vest worth 0.0025 to the fixed-weight baselines: PPO's greedy policy then reached it in 8% of episodes,
# random play in 21%; runs/my_way_home/ppo/seed1 keeps that run). Same budget and preset as grid.yaml.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home.yaml \
#     --root runs/standard-scenarios-my-way-home --export docs/experiments/standard-scenarios/runs-my-way-home
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50"]
