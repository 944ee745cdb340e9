# Layer 1 of the preset (tools/presets.h): the family base on CartPole.
# A2C and IV-A2C (needs head, one critic output per utility) on CartPole, tuned here: 8 envs, 5-step returns,
# RMSprop 7e-4, no entropy bonus.
steps: 200000
num_envs: 8
log_interval: 10000
ac:
  n_steps: 5
  gamma: 0.99
  gae_lambda: 1.0
  optimizer: rmsprop
  lr: 0.0007
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  hidden: 64
  mlp_hidden: [64]
  trunk: separate
