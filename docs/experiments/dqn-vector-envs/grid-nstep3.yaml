# Issue 13: the tuned DQN family (3-step returns, a target copy every 8,000 agent steps) on Defend the Center,
# 500k agent steps, 3 seeds, greedy evaluation over 50 episodes. Run from the repository root:
#   build/release/tools/ivrl-sweep docs/experiments/dqn-vector-envs/grid-nstep3.yaml --root runs/dqn-nstep3 \
#     --export docs/experiments/dqn-vector-envs/nstep3
#   build/release/tools/ivrl-report docs/experiments/dqn-vector-envs/nstep3 --out docs/experiments/dqn-vector-envs/nstep3-report
algos: [dqn, iv-dqn, double-dqn, dueling-dqn]
envs: [defend_the_center]
seeds: [1, 2, 3]
steps: 500000
set: ["eval_episodes=50"]
