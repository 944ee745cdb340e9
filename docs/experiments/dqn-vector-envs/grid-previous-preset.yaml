# Issue 13's baseline: the tuned DQN-family preset as it was before the vector-env work (bd36ebb: one env,
# Nature CNN, 512-unit heads, an update every 4 agent steps, 1-step returns, a target copy every 2,000 steps,
# epsilon over the first 10%), on Defend the Center at 500k agent steps, 3 seeds, greedy over 50 episodes.
# About 82 agent steps/s: 1h40 per run, 12 runs; two at a time on 2 cores (one thread each). Rerun resumes;
# finished runs are exported (small outputs, to commit) and not run again on another machine:
#   build/release/tools/ivrl-sweep docs/experiments/dqn-vector-envs/grid-previous-preset.yaml \
#     --root runs/dqn-previous-preset --jobs 2 --export docs/experiments/dqn-vector-envs/previous-preset
algos: [dqn, iv-dqn, double-dqn, dueling-dqn]
envs: [defend_the_center]
seeds: [1, 2, 3]
steps: 500000
set: ["eval_episodes=50", "num_envs=1", "torch_threads=1", "log_interval=5000", "dqn.cnn=nature",
      "dqn.trunk_fc=0", "dqn.hidden=512", "dqn.train_freq=4", "dqn.target_update_interval=2000", "dqn.n_step=1",
      "dqn.epsilon_fraction=0.1"]
