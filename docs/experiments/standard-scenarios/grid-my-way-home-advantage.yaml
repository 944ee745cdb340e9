# my_way_home without PPO's per-minibatch advantage normalisation. The reward is sparse (+1 at the vest,
# -0.0001 per tic): in a rollout without the vest the advantages are the critic's noise, and normalising
# them per minibatch blows that noise up to unit scale, which pushed the 8-action policy (three buttons,
# gamma 0.99) to one action by 280k steps (entropy 0.01). Unnormalised, a rollout without the vest moves the
# policy little and the entropy bonus keeps it exploring. gamma 0.995; with the agent's three buttons
# (grid-my-way-home-buttons.yaml) and with the scenario's five. Same budget and preset otherwise.
# Result: both stopped at 170k steps (not exported): unnormalised, the policy never left the uniform
# distribution (entropy ln 8 = 2.08 and ln 32 = 3.47 at every log row), training scores -0.12 to 0.17, random
# play's level: the advantages (a reward of 0.25 once per ~2 episodes per env) are too small against Adam's
# step at this learning rate to move it.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-advantage.yaml \
#     --root runs/standard-scenarios-my-way-home-advantage \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-advantage
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995", "ac.normalize_advantage=false"]
variants:
  buttons3: ["env.game.buttons=[TURN_LEFT, TURN_RIGHT, MOVE_FORWARD]"]
  buttons5: []
