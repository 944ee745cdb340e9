#include "agents/policy.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstdint>

#include "agents/actor_critic.h"
#include "agents/checkpoint.h"
#include "agents/dqn.h"
#include "agents/run_memory.h"
#include "agents/state_archive.h"
#include "core/config.h"
#include "core/error.h"
#include "core/memory.h"
#include "envs/registry.h"

namespace ivrl::agents {

namespace {

class DqnPolicy : public Policy {
 public:
  DqnPolicy(const envs::EnvSpec& spec, const TrainConfig& config, torch::Device device)
      : agent_(spec, config.dqn, device, config.seed) {}
  Acting act(const torch::Tensor& obs, ActionChoice choice, const std::vector<std::uint8_t>& /*starts*/) override {
    if (choice == ActionChoice::kSample) {
      throw UsageError("a DQN-family agent has no action distribution to sample; use epsilon for random actions");
    }
    return agent_.act(obs, 0.0);
  }
  bool stochastic() const override { return false; }
  DqnAgent& agent() { return agent_; }

 private:
  DqnAgent agent_;
};

class ActorCriticPolicy : public Policy {
 public:
  ActorCriticPolicy(const envs::EnvSpec& spec, const TrainConfig& config, torch::Device device)
      : agent_(spec, config.ac, device, config.seed) {}
  Acting act(const torch::Tensor& obs, ActionChoice choice, const std::vector<std::uint8_t>& starts) override {
    agent_.begin_episodes(state_, obs.size(0), starts);
    AcAction a = agent_.act(obs, /*greedy=*/choice == ActionChoice::kGreedy, &state_);
    return Acting{std::move(a.actions), a.weights, {}};
  }
  bool stochastic() const override { return true; }
  ActorCriticAgent& agent() { return agent_; }

 private:
  ActorCriticAgent agent_;
  torch::Tensor state_;  ///< a recurrent policy's per-env states
};

template <class P>
std::unique_ptr<Policy> load_into(const envs::EnvSpec& spec, const TrainConfig& config, torch::Device device,
                                  const Archive& agent_archive) {
  auto policy = std::make_unique<P>(spec, config, device);
  policy->agent().load_state(agent_archive);
  return policy;
}

}  // namespace

LoadedPolicy load_policy(const std::string& dir, torch::Device device) {
  Archive archive;
  CheckpointTexts texts;
  const CheckpointMeta meta = open_checkpoint(dir, archive, &texts);
  LoadedPolicy loaded;
  ConfigSchema schema;
  loaded.config.describe(schema);
  load_yaml_string(texts.config_yaml, dir + "/config.yaml", schema);
  loaded.config.apply_algorithm();
  loaded.config.env.scenario_text = texts.scenario_yaml;  // the scenario the agent was trained on
  loaded.spec = envs::make_env_factory(loaded.config.env)(0)->spec();
  check_matches(dir, meta, loaded.config.algo, loaded.spec);
  // The networks are built before their state is read: a config describing far more than state.pt holds (its
  // parameters alone are in it) is inconsistent, and is refused before the allocation.
  const std::uint64_t networks = estimate_run_memory(loaded.config, loaded.spec).network;
  const auto state_bytes = static_cast<std::uint64_t>(std::max<std::int64_t>(meta.state_bytes, 0));
  if (networks / 8 > state_bytes + (std::uint64_t{64} << 20)) {
    throw CheckpointError(
        fmt::format("{}/config.yaml: describes networks of about {}, but state.pt holds {}; the "
                    "checkpoint is inconsistent (an edited config?); use an intact checkpoint",
                    dir, format_bytes(networks), format_bytes(state_bytes)));
  }
  try {
    const Archive& agent = archive.child("agent");
    loaded.policy = is_dqn_family(loaded.config.algo)
                        ? load_into<DqnPolicy>(loaded.spec, loaded.config, device, agent)
                        : load_into<ActorCriticPolicy>(loaded.spec, loaded.config, device, agent);
  } catch (const CheckpointError& e) {  // the archive's own ("checkpoint has no 'agent'"): say which file
    throw CheckpointError(fmt::format("{}/state.pt: {}", dir, e.what()));
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError(fmt::format("{}/state.pt: cannot be loaded ({})", dir, first_line(e)));
  }
  return loaded;
}

}  // namespace ivrl::agents
