# my_way_home with the exploration bonus after its scale fix (00450f0): the bonus is now the novelty over the
# root mean square of the envs' discounted novelty sums, not over their standard deviation. The earlier
# novelty runs (grid-my-way-home-novelty.yaml, build e734734) were hit by the old scale's failure: from 70k to
# 190k agent steps, where every frame was about equally novel, the spread of the sums vanished and the bonus
# came to 140-475 novelty units per step (the `bonus` column / c), thousands of times the vest's worth, which
# wrecked the critic (explained variance -2.4 to -7.8 there). With the RMS a steady novelty earns 1 - gamma =
# 0.005 per step, ~2.6 c over a full 525-step episode: c 0.05 -> ~0.13, c 0.1 -> ~0.26, against the vest's
# 0.25 under the baselines' fixed weights. gamma 0.995 as in the best bonus-free try (grid-my-way-home-gamma.yaml).
#   ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-novelty-rms.yaml --jobs 2 \
#     --root runs/standard-scenarios-my-way-home-novelty-rms \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-novelty-rms
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995"]
variants:
  novelty0.05: ["ac.novelty=0.05"]
  novelty0.1: ["ac.novelty=0.1"]
