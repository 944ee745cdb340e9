# Tuning PPO on the Arena (issue 14) with fewer buttons for the agent. With the scenario's 7 buttons (128
# actions) the tuned PPO commits early (entropy 2.6 by 190k steps) and drifts back to near uniform (4.78 of
# ln 128 = 4.85), greedy 6.48 at 1M steps (random play 3.84, target 19.2). Candidates: Defend the Center's
# three buttons (turn and shoot, 8 actions), and the same with MOVE_FORWARD (16 actions: reach the pickups).
# Random play stays the scenario's own 7 buttons (the target's baseline). One seed, the default budget,
# greedy over 50 episodes; the rest of the tuned PPO preset unchanged. Not run yet (2026-12-17).
#   build/release/tools/ivrl-sweep docs/experiments/arena-tuning/grid-ppo-buttons.yaml \
#     --root runs/arena-tuning-ppo-buttons --export docs/experiments/arena-tuning/runs
#   build/release/tools/ivrl-report docs/experiments/arena-tuning/runs --out docs/experiments/arena-tuning/report
algos: [ppo]
envs: [arena]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50"]
variants:
  turn-attack: ["env.game.buttons=[TURN_LEFT, TURN_RIGHT, ATTACK]"]
  turn-forward-attack: ["env.game.buttons=[TURN_LEFT, TURN_RIGHT, MOVE_FORWARD, ATTACK]"]
