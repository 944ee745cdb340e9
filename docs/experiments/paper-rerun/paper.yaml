# The paper re-run at the paper's reference settings (issue 14; --preset paper: 640x480 RGB, the paper's
# crop, 84x84 gray, frame skip 2, one env, the reference hyperparameters). The paper trains 10,000 episodes
# (several million agent steps per run, 2-3 hours each for IV-DQN here: ~250 hours for 8 algorithms x 4
# scenarios x 3 seeds), which this machine cannot afford; this grid is the affordable subset: the paper's two
# IV algorithms and their baselines on Defend the Center, 500k agent steps, 3 seeds: at the measured paper
# preset rates (scripts/perf-guards.sh paper: IV-DQN ~790, IV-A2C ~270 agent steps/s) ~11 min per DQN-family
# run and ~31 min per A2C-family run, ~4.3 hours for the 12 runs.
algos: [dqn, iv-dqn, a2c, iv-a2c]
envs: [defend_the_center]
seeds: [1, 2, 3]
steps: 500000
preset: paper
set: ["eval_episodes=50"]
