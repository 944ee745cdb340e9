# Layer 1 of the preset (tools/presets.h): the family base, for the four shipped first-person scenarios.
# A2C and IV-A2C, tuned here on defend_the_center (a starting point on the other three): 160x120 gray render,
# frame skip 4, 84x84 frames stacked 4; 16 envs x 5-step returns, RMSprop 7e-4, one light CNN trunk (with a
# 256-unit layer) shared by linear heads.
# Reached by A2C at 1M agent steps, greedy over 50 episodes, mean over seeds (docs/results.md; the tuned
# grid's cells, docs/experiments/paper-rerun/run.sh tuned): Defend the Center 27.16 over 3 seeds (target >= 18,
# random 0.61), Defend the Line 31.53 over 3 (target >= 22, random 13.05), Deadly Corridor 1729 with the vest
# in 67% of episodes over 3 (88, 88, 26; target >= 50%, random 105 and 0%), Arena 3.75 over 3 (target
# >= 19.2, 5x random 3.84: missed by 5.1x). IV-A2C: 26.11, 18.41, 517 (vest 5%), 4.91. On the Arena the
# policy stays uniform over the 128 actions (entropy ln 128 throughout); ent_coef 0.001 reached 3.48 and
# n_steps 20 6.48 (docs/experiments/arena-tuning/). For scale: a scripted turret that reads the game state
# scores 9.67 there (ivrl-rollout --env arena --policy turret; docs/results.md).
# update_chunks 2: each update's gradient as two chunks on the two torch threads, summed in order (the same
# math; on 2 cores PPO 1,081-1,256 -> 1,507-1,538 agent steps/s, A2C 2,616-3,244 -> 3,072-3,594;
# ivrl-bench train --algo ALGO --env defend_the_center --set ac.update_chunks=1|2, interleaved).
steps: 500000
num_envs: 16
torch_threads: 2
log_interval: 10000
env:
  game: {width: 160, height: 120, format: gray, frame_skip: 4}
  frames: {enabled: true, width: 84, height: 84, stack: 4}
ac:
  update_chunks: 2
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
