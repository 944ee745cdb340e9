# my_way_home with an exploration bonus (`ac.novelty`: random network distillation, agents/novelty_bonus.h)
# on top of the best 1M-step try so far (gamma 0.995: grid-my-way-home-gamma.yaml). In every earlier try the
# critic's explained variance stayed near 0: no policy learned where the vest is, and the argmax policy
# pushes into a corner. The bonus pays for reaching frames the predictor has not yet learned, so the
# policy is pushed through the maze's rooms rather than around its start. Two strengths: the bonus is
# episodic and reaching the vest ends the episode, so a bonus worth more than the vest's +1 over an episode
# would teach the agent to avoid it. A first start (build 24d8f48, cumulative moments for the bonus scale)
# was stopped at 230k steps: the predictor's error fell 27x in 50k steps and the bonus with it (1e-5 per
# agent step at 0.05), so those runs were the gamma run again (score 0.03 / -0.05 at 230k); the moments now
# forget 5% per rollout (build e734734).
#   ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-novelty.yaml --jobs 2 \
#     --root runs/standard-scenarios-my-way-home-novelty \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-novelty
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995"]
variants:
  novelty0.05: ["ac.novelty=0.05"]
  novelty0.2: ["ac.novelty=0.2"]
