# Layer 1 of the preset (tools/presets.h): the family base, for the four shipped first-person scenarios.
# A2C and IV-A2C with the paper's reference settings (shared/reference/ivrl.md): 640x480 RGB render, crop
# (bottom 1/12, 3/32 of the width each side), 84x84 gray stacked 4, frame skip 2, one env; Adam, actor lr
# 1e-4, critic lr 5e-4 (IV-A2C's needs lr 1e-4: paper__iv-a2c__scenarios.yaml), gamma 0.99, 100-step
# returns, entropy 0.001 summed over the rollout (the reference's form: 100x a mean), value 0.5, no gradient
# clipping, the policy term on pi (the paper's and the reference's form), one Nature CNN trunk per head.
steps: 5000000
num_envs: 1
log_interval: 10000
env:
  game: {width: 640, height: 480, format: rgb, frame_skip: 2}
  frames: {enabled: true, width: 84, height: 84, stack: 4, crop: {bottom: 0.0833333, left: 0.09375, right: 0.09375}}
ac:
  n_steps: 100
  gamma: 0.99
  gae_lambda: 1.0
  optimizer: adam
  lr: 0.0001
  critic_lr: 0.0005
  ent_coef: 0.001
  entropy_reduction: sum
  vf_coef: 0.5
  max_grad_norm: 0
  actor_objective: prob
  trunk: separate
  cnn: nature
  hidden: 512
