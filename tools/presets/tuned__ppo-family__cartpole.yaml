# Layer 1 of the preset (tools/presets.h): the family base on CartPole.
# PPO and IV-PPO (needs head, one critic output per utility) on CartPole, tuned here: 8 envs x 32 steps, 20
# epochs over one minibatch of 256, GAE 0.8, gamma 0.98, Adam 1e-3 annealed to 0.
steps: 100000
num_envs: 8
log_interval: 10000
ac:
  n_steps: 32
  gamma: 0.98
  gae_lambda: 0.8
  optimizer: adam
  lr: 0.001
  anneal_lr: true
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  epochs: 20
  minibatches: 1
  clip_range: 0.2
  hidden: 64
  mlp_hidden: [64]
  trunk: separate
