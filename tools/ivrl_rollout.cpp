// ivrl-rollout: plays episodes of an env with a random or scripted policy and reports the contract's
// statistics (score, episode_tics, kills, final_health, final_ammo, died, goal: mean and std), optionally as JSON
// and as an MP4 of what the agent sees.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/files.h"
#include "core/json_writer.h"
#include "core/rng.h"
#include "envs/episode_log.h"
#include "envs/frame_pipeline.h"
#include "envs/game/buttons.h"
#include "envs/game/game_env.h"
#include "envs/game/turret_policy.h"
#include "envs/mp4_file.h"
#include "envs/registry.h"
#include "envs/vector_env.h"
#include "envs/video_writer.h"
#include "tools/cli.h"
#include "tools/env_flags.h"

namespace {

using namespace ivrl;

struct RolloutConfig {
  envs::EnvConfig env;            ///< which env
  std::string policy = "random";  ///< random, buttons:B1+B2 (held every step) or turret
  int episodes = 100;             ///< episodes to play
  std::uint64_t seed = 0;         ///< seed of the episodes and of the random policy

  void describe(ConfigSchema& schema) {
    schema.section("env", &env, "the environment");
    schema.add("policy", &policy,
               "random, buttons:B1+B2 to hold those buttons every step, or turret (turn to the nearest visible "
               "monster and fire; reads the game's state)");
    schema.add("episodes", &episodes, "episodes to play").min(1).max(10000000);
    schema.add("seed", &seed, "seed of the episodes and of the random policy");
  }
};

/// Steps an episode of an env without a timeout may last before the rollout calls the scenario broken: a
/// scenario where nothing ends an episode would otherwise play forever (400,000 tics at frame skip 4).
constexpr std::int64_t kMaxUntimedEpisodeSteps = 100000;

/// Where the policy was set, as the user wrote it ("--policy turret", "--set policy=turret", "c.yaml:3").
using PolicySource = std::string;

/// Each step's action for the rollout's one env.
using ActionFn = std::function<int(const envs::VectorEnv& env)>;

/// The action "buttons:B1+B2" holds.
int held_action(const std::string& policy, const PolicySource& source, const envs::EnvSpec& spec) {
  const std::string prefix = "buttons:";
  if (policy.rfind(prefix, 0) != 0) {
    throw UsageError(fmt::format("{}: unknown policy; use random, buttons:B1+B2 or turret", source));
  }
  if (spec.buttons.empty()) {
    throw UsageError(fmt::format("{}: '{}' has no buttons; use the random policy", source, spec.name));
  }
  std::vector<std::string> pressed;
  const std::string list = policy.substr(prefix.size());
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t plus = list.find('+', start);
    const std::string name = list.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
    if (name.empty()) {
      throw UsageError(fmt::format("{}: a button name is empty; give buttons:B1+B2 with this env's buttons", source));
    }
    if (std::find(pressed.begin(), pressed.end(), name) != pressed.end()) {
      throw UsageError(fmt::format("{}: button '{}' is listed twice", source, name));
    }
    pressed.push_back(name);
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  try {
    return envs::game::action_for_buttons(spec.buttons, pressed);
  } catch (const EnvError& e) {
    throw UsageError(fmt::format("{}: {}", source, e.what()));
  }
}

/// The game inside `env` (under a frame pipeline, if any), or null for an env that is not a game.
const envs::game::GameEnv* game_env_of(const envs::Env& env) {
  if (const auto* pipeline = dynamic_cast<const envs::FramePipelineEnv*>(&env)) return game_env_of(pipeline->inner());
  return dynamic_cast<const envs::game::GameEnv*>(&env);
}

/// The turret for env's game; a UsageError when env is not a first-person scenario or lacks its buttons.
ActionFn turret(const envs::VectorEnv& env, const PolicySource& source) {
  const envs::game::GameEnv* game_env = game_env_of(env.env(0));
  if (game_env == nullptr) {
    throw UsageError(fmt::format("{}: '{}' is not a first-person scenario", source, env.spec().name));
  }
  try {
    return [game_env, policy = envs::game::TurretPolicy(env.spec().buttons)](const envs::VectorEnv&) {
      return policy.action(game_env->game());
    };
  } catch (const EnvError& e) {
    throw UsageError(fmt::format("{}: {}", source, e.what()));
  }
}

/// The policy `policy` names for `env`: random (seeded from `seed`), a held set of buttons, or the turret.
ActionFn make_policy(const std::string& policy, const PolicySource& source, const envs::VectorEnv& env,
                     std::uint64_t seed) {
  if (policy == "random") {
    auto rng = std::make_shared<Rng>(derive_seed(seed, "policy"));
    const auto n = static_cast<std::uint32_t>(env.spec().num_actions);
    return [rng, n](const envs::VectorEnv&) { return static_cast<int>(rng->below(n)); };
  }
  if (policy == "turret") return turret(env, source);
  const int action = held_action(policy, source, env.spec());
  return [action](const envs::VectorEnv&) { return action; };
}

/// Refuses a setting of `schema` (the rollout's) that the env `config` names would ignore.
void check_env_settings_apply(const envs::EnvConfig& config, const ConfigSchema& schema) {
  for (const AssignedField& field : assigned_fields(schema)) {
    if (field.key.rfind("env.", 0) != 0) continue;
    const std::string why = envs::inert_env_setting(config, field.key.substr(4));
    if (!why.empty()) {
      throw ConfigError(fmt::format("{}: {} is {}; it would be ignored, so remove it", field.source, field.key, why));
    }
  }
}

/// Where `schema`'s policy was set; "--policy random" when it was not.
PolicySource policy_source(const ConfigSchema& schema) {
  PolicySource source = "--policy random";
  for (const AssignedField& field : assigned_fields(schema)) {
    if (field.key == "policy") source = field.source;
  }
  return source;
}

/// Throws EnvError when an episode of `spec`'s env, one without a timeout, has gone `steps` steps without
/// ending and `steps` has reached kMaxUntimedEpisodeSteps.
void check_episode_ends(const envs::EnvSpec& spec, std::int64_t steps) {
  if (spec.max_episode_tics > 0 || steps < kMaxUntimedEpisodeSteps) return;
  throw EnvError(
      fmt::format("{}: an episode went on for {} steps without ending; the scenario has no "
                  "episode_timeout and nothing ended it, so give it one",
                  spec.name, steps));
}

int rollout(const RolloutConfig& config, const PolicySource& source, const std::string& json_path,
            const std::string& video_path) {
  envs::VectorEnv env(envs::make_env_factory(config.env), envs::VectorEnvOptions{1, 1, config.seed});
  const envs::EnvSpec& spec = env.spec();
  const ActionFn choose = make_policy(config.policy, source, env, config.seed);
  std::unique_ptr<envs::VideoWriter> video;
  if (!video_path.empty()) {
    const double fps = 35.0 / spec.frame_skip;
    video = std::make_unique<envs::VideoWriter>(video_path, spec, fps, /*target_width=*/480);
  }
  std::vector<std::uint8_t> batch(env.batch_bytes());
  std::vector<int> action(1, 0);
  envs::EpisodeLog log;
  env.reset(batch);
  if (video) video->write(batch.data());
  std::int64_t episode_steps = 0;
  StopSignals::install();  // Ctrl-C ends the episodes at once; the staged video is removed, nothing written
  while (log.size() < static_cast<std::size_t>(config.episodes) && !StopSignals::requested()) {
    action[0] = choose(env);
    env.step(action, batch);
    if (!env.done(0)) check_episode_ends(spec, ++episode_steps);
    if (env.done(0)) {
      episode_steps = 0;
      log.add(env.episode(0));
      if (video) video->write(env.final_observation(0).data());
    }
    if (video && log.size() < static_cast<std::size_t>(config.episodes)) video->write(batch.data());
  }
  ivrl::tools::throw_if_interrupted(fmt::format("{} of {} episodes", log.size(), config.episodes));
  const std::vector<envs::MetricSummary> summary = log.summarize();
  fmt::print("{}: {} episodes, policy {}, frame skip {}, {} actions\n", spec.name, log.size(), config.policy,
             spec.frame_skip, spec.num_actions);
  fmt::print("{:<14}{:>12}{:>12}\n", "metric", "mean", "std");
  for (const envs::MetricSummary& m : summary) fmt::print("{:<14}{:>12.3f}{:>12.3f}\n", m.name, m.mean, m.std);
  if (!json_path.empty()) {
    JsonObject json;
    json.add("env", spec.name).add("policy", config.policy).add("frame_skip", spec.frame_skip);
    for (const envs::MetricSummary& m : summary) json.add(m.name + "_mean", m.mean).add(m.name + "_std", m.std);
    json.add("episodes", static_cast<double>(log.size()));
    json.write(json_path);
  }
  if (video) {
    video->finish();
    fmt::print("video: {} ({} frames)\n", video_path, video->frames());
  }
  return kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-rollout", [&] {
    CLI::App app("ivrl-rollout: play episodes with a random or scripted policy and report their statistics",
                 "ivrl-rollout");
    ivrl::tools::EnvFlags env_flags;
    std::string policy, episodes, seed, json, video, config_file;
    std::vector<std::string> sets;
    env_flags.add_to(app, true);
    app.add_option("--policy", policy, "random (default), buttons:B1+B2 to hold those buttons, or turret");
    app.add_option("--episodes", episodes, "episodes to play (default 100)");
    app.add_option("--seed", seed, "seed (default 0)");
    app.add_option("--json", json, "write the statistics to this JSON file");
    app.add_option("--video", video, "write an MP4 of the agent's view to this file");
    app.add_option("--config", config_file, "YAML file overlaid on the defaults");
    app.add_option("--set", sets, "key=value override, applied last (repeatable)");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;

    RolloutConfig config;
    ivrl::ConfigSchema schema;
    config.describe(schema);
    if (!config_file.empty()) ivrl::load_yaml_file(config_file, schema);
    env_flags.apply(schema, "env");
    ivrl::tools::apply_flag(schema, "policy", "--policy", policy);
    ivrl::tools::apply_flag(schema, "episodes", "--episodes", episodes);
    ivrl::tools::apply_flag(schema, "seed", "--seed", seed);
    for (const std::string& assignment : sets) ivrl::apply_override(schema, assignment);
    check_env_settings_apply(config.env, schema);
    // What the command reads: the config file and a scenario given as a file.
    const std::vector<std::string> inputs = {config_file.empty() ? std::string() : config_file, config.env.name};
    if (!json.empty()) ivrl::check_output_path(json, "--json");
    if (!video.empty()) ivrl::check_output_path(video, "--video");
    if (!video.empty()) ivrl::envs::check_mp4_name(video, "--video");
    if (!json.empty()) ivrl::check_not_an_input(json, "--json", inputs);
    if (!video.empty()) ivrl::check_not_an_input(video, "--video", inputs);
    if (!json.empty() && !video.empty()) ivrl::check_distinct_outputs(json, video);
    return rollout(config, policy_source(schema), json, video);
  });
}
