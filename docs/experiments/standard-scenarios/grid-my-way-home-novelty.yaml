# my_way_home with an exploration bonus (`ac.novelty`: random network distillation, agents/novelty_bonus.h)
# on top of the best 1M-step try so far (gamma 0.995: grid-my-way-home-gamma.yaml). In every earlier try the
# critic's explained variance stayed near 0: no policy learned where the vest is, and the argmax policy
# pushes into a corner. The bonus pays for reaching frames the predictor has not yet learned, so the
# policy is pushed through the maze's rooms rather than around its start. Two strengths: the bonus is
# episodic and reaching the vest ends the episode, so a bonus worth more than the vest's +1 over an episode
# would teach the agent to avoid it. A first start (build 24d8f48, cumulative moments for the bonus scale)
# was stopped at 230k steps: the predictor's error fell 27x in 50k steps and the bonus with it (1e-5 per
# agent step at 0.05), so those runs were the gamma run again (score 0.03 / -0.05 at 230k); the moments now
# forget 5% per rollout (build e734734). With those, 0.05 and 0.2 were stopped at 540k steps (progress in
# runs-my-way-home-novelty-strong/): the baselines learn 0.25 x the scenario reward, so the vest is worth
# 0.25 to them, and the bonus came to ~0.37 (0.05) and ~1.4 (0.2) per full episode: both then learned to
# wander (0.2: explained variance 0.95 on the bonus, score -0.17, episodes 2,048 of 2,100 tics at 520k).
# So 0.005 and 0.02 below (~0.03 and ~0.14 per full episode).
# Result (build e734734, runs-my-way-home-novelty/): no help. Greedy at 1M -0.209, vest 0% for both (every
# episode stuck until the timeout); sampled (ivrl-eval --checkpoint RUN/checkpoints/latest --episodes 200
# --actions sample: eval-sampled.json) 0.179 +- 0.530, vest 35% (0.005) and 0.076 +- 0.481, 26% (0.02),
# against the bonus-free gamma run's 0.273 / 44%; the best periodic checkpoint greedy over 50 fresh episodes
# (eval-best-greedy.json) -0.094 / 10% and -0.162 / 4%. Training score over the last 10 rows 0.089 and
# 0.078, explained variance -1.80 and -0.28 (the critic still does not predict the vest).
# Built before 00450f0, which divides by the novelty sums' root mean square instead of their standard
# deviation (that can vanish where every frame is equally novel); these runs did not meet that case: their
# bonus stayed between 0.001 and 0.023 per step per unit of c (the `bonus` column / c).
#   ivrl-sweep docs/experiments/standard-scenarios/grid-my-way-home-novelty.yaml --jobs 2 \
#     --root runs/standard-scenarios-my-way-home-novelty \
#     --export docs/experiments/standard-scenarios/runs-my-way-home-novelty
algos: [ppo]
envs: [my_way_home]
seeds: [1]
steps: 1000000
set: ["eval_episodes=50", "ac.gamma=0.995"]
variants:
  novelty0.005: ["ac.novelty=0.005"]
  novelty0.02: ["ac.novelty=0.02"]
