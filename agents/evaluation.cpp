#include "agents/evaluation.h"

#include <torch/torch.h>

#include "agents/obs_view.h"
#include "core/rng.h"
#include "core/signals.h"

namespace ivrl::agents {

envs::EpisodeLog evaluate_policy(const PolicyFn& policy, const envs::EnvConfig& env_config, int episodes,
                                 std::uint64_t seed, const StepObserver& observer) {
  envs::VectorEnv env(envs::make_env_factory(env_config), envs::VectorEnvOptions{1, 1, derive_seed(seed, "eval")});
  const envs::EnvSpec& spec = env.spec();
  std::vector<std::uint8_t> batch(env.batch_bytes());
  const torch::Tensor obs = batch_view(batch, spec, 1);
  envs::EpisodeLog log;
  env.reset(batch);
  std::vector<std::uint8_t> starts = {1};
  const std::int64_t max_steps = static_cast<std::int64_t>(episodes) * kMaxEvalStepsPerEpisode;
  for (std::int64_t step = 0; static_cast<int>(log.size()) < episodes && step < max_steps && !StopSignals::requested();
       ++step) {
    env.step(policy(obs, starts), batch);
    if (observer) observer(env, batch);
    starts[0] = env.done(0) ? 1 : 0;
    if (env.done(0)) log.add(env.episode(0));
  }
  return log;
}

}  // namespace ivrl::agents
