# my_way_home with 5x the tuned preset's entropy bonus (ac.ent_coef 0.05): with 0.01 PPO's policy entropy fell
# from 3.4 (ln 32 = 3.47) to 0.2-0.5 by 350k steps and the agent stopped finding the vest
# (runs-my-way-home/). Same budget and preset otherwise.
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-entropy.yaml \
#     --root runs/standard-scenarios-my-way-home-entropy \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-entropy
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.ent_coef=0.05"]
