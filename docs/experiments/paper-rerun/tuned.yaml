# The paper re-run at the tuned settings (issue 14): every algorithm on the paper's four scenarios, 3 seeds,
# the grid's budget of 1M agent steps per run (the presets' default is 500k), greedy evaluation over 50 episodes. Budget on this 2-core
# machine (one run at a time, 2 threads): A2C family ~5.5 min per run, PPO family
# ~27 min (Defend the Center PPO seed 1: 1,747 s, ~2 min of it paused), DQN family ~15 min: ~25 hours for
# the 96 runs. docs/experiments/paper-rerun/run.sh runs what is missing and
# regenerates docs/results/. The cells exported so far ran on the build of commit cba4053, whose tuned
# actor-critic presets had no update_chunks (1); from 728cd24 they use 2 (the same math, other rounding), so
# a cell started on the old build resumes only there (its stored config differs): finish it with that build
# (IVRL_BIN=DIR run.sh tuned) or remove its run directory to start it again.
algos: [a2c, iv-a2c, ppo, iv-ppo, dqn, iv-dqn, double-dqn, dueling-dqn]  # cheapest first
envs: [defend_the_center, defend_the_line, deadly_corridor, arena]
seeds: [1, 2, 3]
steps: 1000000
set: ["eval_episodes=50"]
