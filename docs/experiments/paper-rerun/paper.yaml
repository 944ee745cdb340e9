# The paper re-run at the paper's reference settings (issue 14; --preset paper: 640x480 RGB, the paper's
# crop, 84x84 gray, frame skip 2, one env, the reference hyperparameters). The paper trains 10,000 episodes
# (several million agent steps per run, 2-3 hours each for IV-DQN here: ~250 hours for 8 algorithms x 4
# scenarios x 3 seeds), which this machine cannot afford; this grid is the affordable subset: the paper's two
# IV algorithms and their baselines on Defend the Center, 500k agent steps, 3 seeds (~4.5 hours for IV-DQN's
# three runs at ~500 agent steps/s, ~35 min for IV-A2C's at ~230).
algos: [dqn, iv-dqn, a2c, iv-a2c]
envs: [defend_the_center]
seeds: [1, 2, 3]
steps: 500000
preset: paper
set: ["eval_episodes=50"]
