# Layer 1 of the preset (tools/presets.h): the family base, for the four shipped first-person scenarios.
# PPO and IV-PPO, tuned here on defend_the_center (a starting point on the other three): 160x120 gray render,
# frame skip 4, 84x84 frames stacked 4; 8 envs x 128 steps, 4 epochs of 4 minibatches, GAE 0.95, Adam 2.5e-4
# annealed, one light CNN trunk (with a 256-unit layer) shared by linear heads (the Nature CNN trains 3.5x
# slower on these 2 cores).
# Reached by PPO at 1M agent steps, greedy over 50 episodes, mean over seeds (docs/results.md; the tuned grid's
# cells, docs/experiments/paper-rerun/run.sh tuned): Defend the Center 26.97 (3 seeds; target >= 18), Defend
# the Line 28.02 (3 seeds: 35.76, 27.44, 20.86; target >= 22, random 13.05), Deadly Corridor the vest in 79%
# of episodes (3 seeds: 92%, 56%, 90%; target >= 50%, random 105 and 0%), Arena 4.76 (3 seeds: 6.48, 4.50,
# 3.30; target >= 19.2, 5x random 3.84: missed by 4.0x; seed 1's training score ends at 4.6 and its entropy,
# down to 2.6 at 190k steps, back at 4.78 of ln 128 = 4.85; a scripted turret reading the game state scores 9.67:
# ivrl-rollout --env arena --policy turret, docs/results.md).
# update_chunks 2: each update's gradient as two chunks on the two torch threads, summed in order (the same
# math; on 2 cores PPO 1,081-1,256 -> 1,507-1,538 agent steps/s, A2C 2,616-3,244 -> 3,072-3,594;
# ivrl-bench train --algo ALGO --env defend_the_center --set ac.update_chunks=1|2, interleaved).
steps: 500000
num_envs: 8
torch_threads: 2
log_interval: 10000
env:
  game: {width: 160, height: 120, format: gray, frame_skip: 4}
  frames: {enabled: true, width: 84, height: 84, stack: 4}
ac:
  update_chunks: 2
  n_steps: 128
  gamma: 0.99
  gae_lambda: 0.95
  optimizer: adam
  lr: 0.00025
  anneal_lr: true
  ent_coef: 0.01
  vf_coef: 0.5
  max_grad_norm: 0.5
  epochs: 4
  minibatches: 4
  clip_range: 0.2
  trunk: shared
  cnn: light
  trunk_fc: 256
  hidden: 0
