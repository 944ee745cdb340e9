#pragma once
// The DQN-family settings (the `dqn:` section of a training config); torch-free.

#include <cstdint>
#include <string>
#include <vector>

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::agents {

struct DqnConfig {
  bool double_q = false;                       ///< Double DQN: the online net picks a', the target net values it
  bool dueling = false;                        ///< dueling head (ignored by IV-DQN)
  bool innate = false;                         ///< IV-DQN: needs and utility heads, innate reward w·u
  int n_step = 1;                              ///< n-step returns
  double gamma = 0.99;                         ///< discount
  double lr = 1e-4;                            ///< Adam learning rate
  int batch_size = 32;                         ///< transitions per update
  std::int64_t buffer_size = 100000;           ///< replay capacity (transitions)
  std::int64_t learning_starts = 10000;        ///< agent steps before the first update
  int train_freq = 4;                          ///< agent steps (all envs) between updates
  int gradient_steps = 1;                      ///< updates each time
  std::string target_update = "hard";          ///< hard (copy every interval) or soft (τ after each update)
  std::int64_t target_update_interval = 1000;  ///< agent steps between hard copies
  double tau = 0.1;                            ///< soft update rate
  std::string loss = "huber";                  ///< huber or mse
  double max_grad_norm = 10;                   ///< gradient-norm clip (0: none)
  std::string epsilon_schedule = "steps";      ///< steps (linear) or episodes (exponential, as the reference)
  double epsilon_start = 1.0;                  ///< ε at the start
  double epsilon_end = 0.05;                   ///< ε floor
  double epsilon_fraction = 0.1;               ///< steps schedule: fraction of the run spent decaying
  double epsilon_episodes = 100;  ///< episodes schedule: ε = end + (start − end)·exp(−episode / this)
  std::int64_t hidden = 512;      ///< head hidden size
  std::string cnn = "nature";     ///< pixel encoder: nature (Mnih et al. 2015) or light (networks/encoder.h)
  std::int64_t trunk_fc = 0;      ///< a Linear + ReLU closing the encoder, shared by the heads (0: none)
  std::vector<std::int64_t> mlp_hidden = {64, 64};  ///< encoder layers for vector observations
  std::string reward = "fixed";                     ///< baselines: fixed weights over the utilities, or native
  double fixed_weight = 0.25;                       ///< the baselines' weight on every utility

  void describe(ConfigSchema& schema);
};

}  // namespace ivrl::agents
