# my_way_home with the entropy bonus annealed linearly to 0 over the run (ac.anneal_ent_coef), on the best
# 1M-step try so far (grid-my-way-home-gamma.yaml: gamma 0.995, the scenario's five buttons: sampled 0.273,
# vest 44%; greedy -0.209, holding MOVE_FORWARD+MOVE_RIGHT into a corner until the timeout). There the policy
# ended near uniform (entropy 3.38 of ln 32 = 3.47), so its greedy argmax was a near-tie; with the bonus gone
# by the end, PPO trains a sharper policy that meets its own dead ends (a greedy-like policy stuck in a corner
# earns the timeout) and has to learn its way out of them. Same budget and preset otherwise.
# Result (build 89f951e, runs-my-way-home-anneal-entropy/): worse. Greedy -0.116 (vest 8% of 50 episodes;
# random play 0.028, 21%). As the bonus fell the policy sharpened (entropy 0.7 by 470k, 0.16 at the end)
# onto walking into dead ends: the training score fell below random play's from 290k on (-0.09 to -0.16 in
# most rows) and did not recover; the critic explains nothing (explained variance -0.1 to -8.9).
#   build/release/tools/ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-anneal-entropy.yaml \
#     --root runs/standard-scenarios-my-way-home-anneal-entropy \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-anneal-entropy
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995", "ac.anneal_ent_coef=true"]
