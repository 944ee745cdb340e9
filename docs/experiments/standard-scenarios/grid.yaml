# ViZDoom's other standard scenarios (issue 15): does a trained PPO beat random play on each at the default
# budget of 1M agent steps (greedy, 50 episodes), and where do IV-A2C's needs weights go on health_gathering,
# the showcase of the health need? The tuned family presets, unchanged (they were tuned on Defend the Center).
# One seed per cell; ~15 min per PPO run and ~6 min per A2C-family run on this 2-core machine.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid.yaml --root runs/standard-scenarios \
#     --export docs/experiments/standard-scenarios/runs
#   build/release/tools/ivrl-report docs/experiments/standard-scenarios/runs --out docs/experiments/standard-scenarios/report
algos: [ppo]
envs: [basic, take_cover, health_gathering, health_gathering_supreme, my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50"]
