# The paper re-run at the tuned settings (issue 14): every algorithm on the paper's four scenarios, 3 seeds,
# the default budget of 1M agent steps per run, greedy evaluation over 50 episodes. Budget on this 2-core
# machine (one run at a time, 2 threads): A2C family ~5.5 min per run, PPO family ~13.5 min, DQN family
# ~15 min: ~20 hours for the 96 runs. docs/experiments/paper-rerun/run.sh runs what is missing and
# regenerates docs/results/.
algos: [a2c, iv-a2c, ppo, iv-ppo, dqn, iv-dqn, double-dqn, dueling-dqn]  # cheapest first
envs: [defend_the_center, defend_the_line, deadly_corridor, arena]
seeds: [1, 2, 3]
steps: 1000000
set: ["eval_episodes=50"]
