# Layer 1 of the preset (tools/presets.h): the family base on CartPole.
# The DQN family (dqn, double-dqn, dueling-dqn, iv-dqn) on CartPole, tuned here: solves it (greedy return
# >= 195) in about 40k steps, ~30 s on 2 cores.
steps: 40000
log_interval: 2000
dqn:
  lr: 0.001
  batch_size: 64
  buffer_size: 50000
  learning_starts: 1000
  train_freq: 1
  target_update: hard
  target_update_interval: 500
  epsilon_schedule: steps
  epsilon_fraction: 0.25
  epsilon_end: 0.02
  mlp_hidden: [128, 128]
  hidden: 0
