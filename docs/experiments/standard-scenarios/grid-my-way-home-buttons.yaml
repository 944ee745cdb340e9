# my_way_home with three buttons for the agent: TURN_LEFT, TURN_RIGHT, MOVE_FORWARD (8 actions instead of the
# scenario's 32 combinations of 5 buttons: fewer actions that mean the same movements).
# The gamma 0.995 try (grid-my-way-home-gamma.yaml) showed the 32-action policy back at uniform by 1M steps
# (entropy 3.38 of ln 32 = 3.47) and its greedy argmax walking MOVE_FORWARD+MOVE_RIGHT into a corner until the
# timeout. Result: greedy -0.090 (vest 10%), sampled 0.001 (vest 19%, 200 episodes): worse than 5 buttons.
# Random play stays the scenario's own 5 buttons (the acceptance's baseline). Same budget and preset.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-buttons.yaml \
#     --root runs/standard-scenarios-my-way-home-buttons \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-buttons
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "env.game.buttons=[TURN_LEFT, TURN_RIGHT, MOVE_FORWARD]"]
# A gamma 0.99 variant was stopped at 310k steps: its policy had collapsed onto one action (entropy 0.01 of
# ln 8 = 2.08 by 280k, every episode timing out).
variants:
  gamma0.995: ["ac.gamma=0.995"] # the vest is up to ~450 agent steps away: 0.995^450 = 0.10
