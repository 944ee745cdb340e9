# Layer 1 of the preset (tools/presets.h): the family base, for the four shipped first-person scenarios.
# The DQN family (dqn, double-dqn, dueling-dqn, iv-dqn), tuned here on defend_the_center (a starting point on
# the other three): 160x120 gray render, frame skip 4, 84x84 frames stacked 4; 8 envs acting with one batched
# forward pass, the light CNN trunk (16@8x8/4, 32@4x4/2, a 256-unit layer) shared by linear heads, and a
# replay ratio of 1/16 (one batch-32 update per 16 agent steps, counted over all envs: two transitions
# replayed per transition collected), 3-step returns and a target copy every 8,000 agent steps (500 updates).
# Measured (issue 13, docs/experiments/dqn-vector-envs/): 1,000-1,270 agent steps/s on 2 cores while learning
# (DQN / Double / Dueling / IV-DQN 1,127 / 1,021 / 1,138 / 1,157: scripts/perf-guards.sh dqn). Epsilon decays
# over the first 2% of the run (10k of 500k steps). At 500k steps, greedy over 50 episodes, seed means
# (docs/experiments/dqn-vector-envs/nstep3-report/report.md): DQN 16.07 (3 seeds), Double 16.16 (3),
# Dueling 14.85 (3), IV-DQN 15.39 (3). With 1-step returns and a copy every 2,000 steps DQN reached 11.94
# and 5.06 (the training score sagged after 200k).
# At 1M steps (the tuned grid's cells, pinned build cba4053; docs/results.md): Defend the Center DQN 21.77,
# Double 19.55, Dueling 21.30, IV-DQN 20.99 (3 seeds each; target >= 18, random 0.61); the other scenarios'
# cells as they finish (docs/results/tuned/report.md).
# (Before: 1 env, Nature CNN, 512-unit heads, an update every 4 steps: 82 agent steps/s.)
steps: 500000
num_envs: 8
torch_threads: 2
log_interval: 10000
env:
  game: {width: 160, height: 120, format: gray, frame_skip: 4}
  frames: {enabled: true, width: 84, height: 84, stack: 4}
dqn:
  lr: 0.0001
  batch_size: 32
  buffer_size: 100000
  learning_starts: 5000
  train_freq: 16
  gradient_steps: 1
  target_update: hard
  target_update_interval: 8000
  n_step: 3
  epsilon_schedule: steps
  epsilon_fraction: 0.02
  epsilon_end: 0.05
  cnn: light
  trunk_fc: 256
  hidden: 0
