#include "agents/training_loop.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <cmath>

#include "agents/actor_critic_training.h"
#include "agents/dqn_training.h"

namespace ivrl::agents {

NonFiniteError::NonFiniteError(std::int64_t step, const std::string& what)
    : Error(fmt::format("step {}: {}; the run stopped (lower the learning rate or clip gradients, then start a "
                        "new run or resume from checkpoints/latest)",
                        step, what),
            kExitFailure),
      step_(step) {}

void check_finite(double value, const char* name, std::int64_t step) {
  if (!std::isfinite(value)) throw NonFiniteError(step, fmt::format("the {} is {}", name, value));
}

void check_finite_parameters(torch::nn::Module& module, std::int64_t step) {
  torch::NoGradGuard no_grad;
  for (const auto& item : module.named_parameters()) {
    if (!torch::isfinite(item.value()).all().item<bool>()) {
      throw NonFiniteError(step, fmt::format("parameter '{}' holds a NaN or an infinity", item.key()));
    }
  }
}

namespace {

// A loop that owns its agent.
template <class Agent, class Loop>
class Owning : public TrainingLoop {
 public:
  template <class AgentConfig>
  Owning(const TrainConfig& config, const envs::EnvSpec& spec, const AgentConfig& agent_config, torch::Device device)
      : agent_(spec, agent_config, device, config.seed), loop_(config, agent_) {}

  TrainResult run(const LoopHooks& hooks) override { return loop_.run(hooks); }
  void save(Archive& archive) override { loop_.save(archive); }
  void load(const Archive& archive) override { loop_.load(archive); }
  void save_model(const std::string& path) override { loop_.save_model(path); }
  envs::EpisodeLog evaluate(int episodes, std::uint64_t seed) override { return loop_.evaluate(episodes, seed); }
  const std::vector<std::string>& metric_names() const override { return loop_.metric_names(); }
  std::int64_t steps() const override { return loop_.steps(); }
  torch::nn::Module& network() override { return loop_.network(); }

 private:
  Agent agent_;
  Loop loop_;
};

}  // namespace

std::unique_ptr<TrainingLoop> make_training_loop(const TrainConfig& config, const envs::EnvSpec& spec,
                                                 torch::Device device) {
  if (is_dqn_family(config.algo)) return std::make_unique<Owning<DqnAgent, DqnLoop>>(config, spec, config.dqn, device);
  return std::make_unique<Owning<ActorCriticAgent, ActorCriticLoop>>(config, spec, config.ac, device);
}

}  // namespace ivrl::agents
