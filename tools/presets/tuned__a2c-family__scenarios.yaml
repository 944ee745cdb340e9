# Layer 1 of the preset (tools/presets.h): the family base, for the four shipped first-person scenarios.
# A2C and IV-A2C, tuned here on defend_the_center (a starting point on the other three): 160x120 gray render,
# frame skip 4, 84x84 frames stacked 4; 16 envs x 5-step returns, RMSprop 7e-4, one light CNN trunk (with a
# 256-unit layer) shared by linear heads.
steps: 500000
num_envs: 16
torch_threads: 2
log_interval: 10000
env:
  game: {width: 160, height: 120, format: gray, frame_skip: 4}
  frames: {enabled: true, width: 84, height: 84, stack: 4}
ac:
  n_steps: 5
  gamma: 0.99
  gae_lambda: 1.0
  optimizer: rmsprop
  lr: 0.0007
  ent_coef: 0.01
  vf_coef: 0.5
  max_grad_norm: 0.5
  trunk: shared
  cnn: light
  trunk_fc: 256
  hidden: 0
