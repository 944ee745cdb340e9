#pragma once
// The actor-critic settings (the `ac:` section of a training config); torch-free. actor_critic.h describes
// the algorithms they switch between.

#include <cstdint>
#include <string>
#include <vector>

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::agents {

struct AcConfig {
  std::string method = "a2c";                       ///< a2c (one update per rollout) or ppo (clipped, minibatch epochs)
  bool innate = false;                              ///< IV-A2C / IV-PPO: needs head, K-output critic, innate advantage
  int n_steps = 5;                                  ///< rollout length T per env
  double gamma = 0.99;                              ///< discount
  double gae_lambda = 1.0;                          ///< GAE λ (1: n-step returns, as A2C)
  std::string optimizer = "rmsprop";                ///< adam or rmsprop
  double lr = 7e-4;                                 ///< actor learning rate (and a shared trunk's)
  double critic_lr = 0;                             ///< critic learning rate (0: lr)
  double needs_lr = 0;                              ///< needs learning rate (0: lr)
  double optimizer_eps = 1e-5;                      ///< Adam/RMSprop ε
  double rmsprop_alpha = 0.99;                      ///< RMSprop smoothing
  bool anneal_lr = false;                           ///< learning rates fall linearly to 0 over the run
  double ent_coef = 0.01;                           ///< entropy bonus
  bool anneal_ent_coef = false;                     ///< the entropy bonus falls linearly to 0 over the run
  std::string entropy_reduction = "mean";           ///< mean or sum of the entropy over an update batch
  double vf_coef = 0.5;                             ///< critic loss weight
  double needs_coef = 1.0;                          ///< needs loss weight
  double max_grad_norm = 0.5;                       ///< gradient-norm clip (0: none)
  std::string actor_objective = "log_prob";         ///< log_prob (unbiased) or prob (the paper's ∂π form)
  int epochs = 4;                                   ///< PPO: passes over each rollout
  int minibatches = 4;                              ///< PPO: minibatches per pass
  double clip_range = 0.2;                          ///< PPO: ratio clip ε
  double clip_range_vf = 0;                         ///< PPO: value clip around the old values (0: none)
  bool normalize_advantage = true;                  ///< PPO: advantages normalised per minibatch
  int update_chunks = 1;                            ///< an update batch's gradient in chunks, one torch thread each
  std::string trunk = "shared";                     ///< shared (one encoder) or separate (one per head)
  std::string cnn = "nature";                       ///< pixel encoder: nature or light
  std::int64_t trunk_fc = 0;                        ///< a Linear + ReLU closing each trunk (0: none)
  std::int64_t hidden = 512;                        ///< head hidden size (0: linear heads)
  std::int64_t gru = 0;                             ///< GRU units after the shared trunk (0: memoryless policy)
  double novelty = 0;                               ///< exploration bonus: RND novelty coefficient (0: none)
  double novelty_lr = 1e-4;                         ///< the novelty predictor's Adam learning rate
  std::vector<std::int64_t> mlp_hidden = {64, 64};  ///< encoder layers for vector observations
  std::string reward = "fixed";                     ///< baselines: fixed weights over the utilities, or native
  double fixed_weight = 0.25;                       ///< the baselines' weight on every utility

  void describe(ConfigSchema& schema);
};

}  // namespace ivrl::agents
