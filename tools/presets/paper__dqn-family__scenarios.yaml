# Layer 1 of the preset (tools/presets.h): the family base, for the four shipped first-person scenarios.
# The DQN family (dqn, double-dqn, dueling-dqn, iv-dqn) with the paper's reference settings
# (shared/reference/ivrl.md): 640x480 RGB render, crop (bottom 1/12, 3/32 of the width each side), 84x84 gray
# stacked 4, frame skip 2, one env; Adam 1e-4, gamma 0.99, replay 1e5, batch 32, one update every 100 steps
# after 10000 transitions, soft tau 0.1 after each update, epsilon = 0.01 + 0.98 exp(-episode / 100).
# torch_threads 2 (not a reference setting): the update every 100 steps runs on both cores; IV-DQN 593 agent
# steps/s vs 427 with one (`ivrl-bench train --algo iv-dqn --env defend_the_center --preset paper
# --loop-steps 5000 --warmup 11000`, issue 13).
steps: 5000000
num_envs: 1
torch_threads: 2
log_interval: 10000
env:
  game: {width: 640, height: 480, format: rgb, frame_skip: 2}
  frames: {enabled: true, width: 84, height: 84, stack: 4, crop: {bottom: 0.0833333, left: 0.09375, right: 0.09375}}
dqn:
  lr: 0.0001
  gamma: 0.99
  batch_size: 32
  buffer_size: 100000
  learning_starts: 10000
  train_freq: 100
  target_update: soft
  tau: 0.1
  loss: mse
  max_grad_norm: 0
  epsilon_schedule: episodes
  epsilon_start: 0.99
  epsilon_end: 0.01
  epsilon_episodes: 100
  hidden: 512
