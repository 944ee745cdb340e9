algo: "dueling-dqn"  # algorithm
env:  # the environment
  name: "defend_the_line"  # environment: cartpole, lure, arena, deadly_corridor, defend_the_center, defend_the_line, or a path to a scenario .yaml
  cartpole:  # CartPole settings
    max_steps: 500  # truncation after this many steps (CartPole-v1: 500)
  game:  # first-person game settings (scenarios)
    width: 160  # render width in pixels
    height: 120  # render height in pixels
    format: "gray"  # gray (1 channel) or rgb (3 planar channels)
    frame_skip: 4  # tics per agent step; only the last is rendered
    buttons: []  # buttons spanning the action space (empty: the scenario's)
    weapon: true  # draw the player's weapon and muzzle flash
    depth: false  # also render a per-pixel depth buffer
    labels: false  # also render a per-pixel object-label buffer
  frames:  # frame preprocessing: gray, crop, resize, stack (pixel envs)
    enabled: true  # preprocess pixel observations (gray, crop, resize, stack)
    gray: true  # convert RGB frames to gray
    crop:  # crop before resizing, as fractions of the frame
      top: 0  # fraction of the height removed at the top
      bottom: 0  # fraction of the height removed at the bottom (paper: 1/12)
      left: 0  # fraction of the width removed on the left (paper: 3/32)
      right: 0  # fraction of the width removed on the right (paper: 3/32)
    width: 84  # output width
    height: 84  # output height
    stack: 4  # frames stacked, oldest first
steps: 1000000  # total agent steps
seed: 2  # run seed
num_envs: 8  # envs stepped together
env_threads: 1  # threads stepping the envs
torch_threads: 1  # torch intra-op threads
device: "auto"  # cpu, cuda or auto
log_interval: 10000  # agent steps between progress rows
eval_episodes: 50  # greedy evaluation episodes at the end
checkpoint_interval: 50000  # agent steps between writes of checkpoints/latest
checkpoint_replay: true  # DQN family: checkpoints hold the replay buffer (exact resume)
eval_interval: 100000  # agent steps between evaluations that keep checkpoints/best (0: none)
eval_periodic_episodes: 10  # greedy episodes per periodic evaluation
dqn:  # DQN-family settings (dqn, double-dqn, dueling-dqn, iv-dqn)
  double_q: false  # Double DQN targets
  dueling: true  # dueling head V + A - mean A
  innate: false  # IV-DQN: needs and utility heads, innate reward w.u
  n_step: 3  # n-step returns
  gamma: 0.99  # discount
  lr: 0.0001  # Adam learning rate
  batch_size: 32  # transitions per update
  buffer_size: 100000  # replay capacity in transitions
  learning_starts: 5000  # agent steps before the first update
  train_freq: 16  # agent steps between updates
  gradient_steps: 1  # updates each time
  target_update: "hard"  # hard copies or soft blends
  target_update_interval: 8000  # agent steps between hard copies
  tau: 0.1  # soft target update rate
  loss: "huber"  # TD loss
  max_grad_norm: 10  # gradient-norm clip (0: none)
  epsilon_schedule: "steps"  # decay by steps (linear) or episodes (exponential)
  epsilon_start: 1  # initial epsilon
  epsilon_end: 0.05  # final epsilon
  epsilon_fraction: 0.02  # steps schedule: fraction of the run spent decaying
  epsilon_episodes: 100  # episodes schedule: decay constant in episodes
  hidden: 0  # head hidden size (0: linear heads)
  cnn: "light"  # pixel encoder
  trunk_fc: 256  # a fully connected layer closing the encoder, shared by the heads (0: none)
  mlp_hidden: [64, 64]  # encoder layer sizes for vector observations
  reward: "fixed"  # baselines: fixed weights over the utilities, or the native reward
  fixed_weight: 0.25  # baselines: the weight on every utility
ac:  # actor-critic settings (a2c, ppo, iv-a2c, iv-ppo)
  method: "a2c"  # a2c (one update per rollout) or ppo (clipped surrogate, minibatch epochs)
  innate: false  # IV-A2C/IV-PPO: needs head, per-utility critic, innate advantage w.A
  n_steps: 5  # rollout length per env
  gamma: 0.99  # discount
  gae_lambda: 1  # GAE lambda (1: n-step returns)
  optimizer: "rmsprop"  # optimizer
  lr: 0.0007  # actor learning rate (and a shared trunk's)
  critic_lr: 0  # critic learning rate (0: lr)
  needs_lr: 0  # needs learning rate (0: lr)
  optimizer_eps: 1e-05  # Adam/RMSprop epsilon
  rmsprop_alpha: 0.99  # RMSprop smoothing constant
  anneal_lr: false  # learning rates fall linearly to 0 over the run
  ent_coef: 0.01  # entropy bonus coefficient
  entropy_reduction: "mean"  # entropy bonus over an update batch: mean, or sum (the reference A2C's: n_steps x the mean)
  vf_coef: 0.5  # critic loss coefficient
  needs_coef: 1  # needs loss coefficient
  max_grad_norm: 0.5  # gradient-norm clip (0: none)
  actor_objective: "log_prob"  # policy term: log_prob (unbiased) or prob (the paper's form)
  epochs: 4  # PPO: passes over each rollout
  minibatches: 4  # PPO: minibatches per pass
  clip_range: 0.2  # PPO: probability-ratio clip
  clip_range_vf: 0  # PPO: value clip around the old values (0: none)
  normalize_advantage: true  # PPO: normalise advantages per minibatch
  trunk: "shared"  # one encoder shared by the heads, or one per head
  cnn: "nature"  # pixel encoder
  trunk_fc: 0  # a fully connected layer closing each trunk (0: none)
  hidden: 512  # head hidden size (0: linear heads)
  mlp_hidden: [64, 64]  # encoder layer sizes for vector observations
  reward: "fixed"  # baselines: fixed weights over the utilities, or the native reward
  fixed_weight: 0.25  # baselines: the weight on every utility
