# IV-A2C and A2C on health_gathering (issue 15): where the needs weights go when health is what keeps the agent
# alive, against the fixed-weight baseline. Same budget and evaluation as grid.yaml, same --root and --export.
algos: [a2c, iv-a2c]
envs: [health_gathering]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50"]
