# Layer 1 of the preset (tools/presets.h): the family base, for the four shipped first-person scenarios.
# The DQN family (dqn, double-dqn, dueling-dqn, iv-dqn), tuned here on defend_the_center (a starting point on
# the other three): 160x120 gray render, frame skip 4, 84x84 frames stacked 4 deep.
steps: 200000
log_interval: 5000
env:
  game: {width: 160, height: 120, format: gray, frame_skip: 4}
  frames: {enabled: true, width: 84, height: 84, stack: 4}
dqn:
  lr: 0.0001
  batch_size: 32
  buffer_size: 100000
  learning_starts: 5000
  train_freq: 4
  target_update: hard
  target_update_interval: 2000
  epsilon_schedule: steps
  epsilon_fraction: 0.1
  epsilon_end: 0.05
  hidden: 512
