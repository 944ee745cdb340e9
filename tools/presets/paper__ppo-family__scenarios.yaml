# Layer 1 of the preset (tools/presets.h): the family base, for the four shipped first-person scenarios.
# PPO and IV-PPO with the paper's reference settings (shared/reference/ivrl.md): 640x480 RGB render, crop
# (bottom 1/12, 3/32 of the width each side), 84x84 gray stacked 4, frame skip 2, one env; PPO: Adam 1e-4,
# GAE 0.95, clip 0.2, 5 epochs of minibatches of 32 (rollout 1000 / 31), entropy 0.001, value 0.5; Nature CNN
# trunk shared by the heads (IV-PPO: paper__iv-ppo__scenarios.yaml).
steps: 5000000
num_envs: 1
log_interval: 10000
env:
  game: {width: 640, height: 480, format: rgb, frame_skip: 2}
  frames: {enabled: true, width: 84, height: 84, stack: 4, crop: {bottom: 0.0833333, left: 0.09375, right: 0.09375}}
ac:
  n_steps: 1000
  gamma: 0.99
  gae_lambda: 0.95
  optimizer: adam
  lr: 0.0001
  critic_lr: 0.0001
  ent_coef: 0.001
  vf_coef: 0.5
  max_grad_norm: 0.5
  epochs: 5
  minibatches: 31
  clip_range: 0.2
  trunk: shared
  cnn: nature
  hidden: 512
