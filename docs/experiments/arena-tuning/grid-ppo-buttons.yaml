# Tuning PPO on the Arena (issue 14) with fewer buttons for the agent. With the scenario's 7 buttons (128
# actions) the tuned PPO commits early (entropy 2.6 by 190k steps) and drifts back to near uniform (4.78 of
# ln 128 = 4.85), greedy 6.48 at 1M steps (random play 3.84, target 19.2). Candidates: Defend the Center's
# three buttons (turn and shoot, 8 actions), and the same with MOVE_FORWARD (16 actions: reach the pickups).
# Random play stays the scenario's own 7 buttons (the target's baseline). One seed, the default budget,
# greedy over 50 episodes; the rest of the tuned PPO preset unchanged.
# Result (pinned build cba4053, 2026-12-21): neither helps. turn-attack 2.56 +- 3.09 (1.18 kills, 683 tics):
# its policy collapsed onto one action (entropy 0.11 at 250k steps, 0.00 at 500k and 750k, 1.93 at the end of
# ln 8 = 2.08) and the greedy episodes are
# those of holding it (the A2C gamma-0.995 cell's argmax gives the very same 2.56 / 1.18 / 683);
# turn-forward-attack 4.34 +- 5.57 (2.02 kills; entropy 2.77 -> 0.05 -> 2.72, training score 3.6-4.8),
# against the 7-button PPO's 6.48 and random play's 3.84.
# Its cells run on the pinned build (HEAD's sweep refuses them: its actor-critic presets differ):
#   docs/experiments/pinned-tools.sh cba4053 bin-cba4053
#   bin-cba4053/ivrl-sweep docs/experiments/arena-tuning/grid-ppo-buttons.yaml \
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
