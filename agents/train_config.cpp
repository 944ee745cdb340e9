#include "agents/train_config.h"

#include <fmt/format.h>

#include <algorithm>
#include <initializer_list>
#include <sstream>

#include "agents/update_sizes.h"
#include "core/config.h"
#include "core/error.h"

namespace ivrl::agents {

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> kNames = {"dqn", "double-dqn", "dueling-dqn", "iv-dqn",
                                                  "a2c", "ppo",        "iv-a2c",      "iv-ppo"};
  return kNames;
}

bool is_dqn_family(const std::string& algo) {
  return algo == "dqn" || algo == "double-dqn" || algo == "dueling-dqn" || algo == "iv-dqn";
}

std::string algorithm_family(const std::string& algo) {
  if (is_dqn_family(algo)) return "dqn";
  return algo == "ppo" || algo == "iv-ppo" ? "ppo" : "a2c";
}

void TrainConfig::describe(ConfigSchema& schema) {
  schema.add("algo", &algo, "algorithm").choices(algorithm_names());
  schema.section("env", &env, "the environment");
  schema.add("steps", &steps, "total agent steps").min(1);
  schema.add("seed", &seed, "run seed");
  schema.add("num_envs", &num_envs, "envs stepped together").min(1).max(4096);
  schema.add("env_threads", &env_threads, "threads stepping the envs").min(1).max(256);
  schema.add("torch_threads", &torch_threads, "torch intra-op threads").min(1).max(256);
  schema.add("device", &device, "cpu, cuda or auto").choices({"cpu", "cuda", "auto"});
  schema.add("log_interval", &log_interval, "agent steps between progress rows").min(1);
  schema.add("eval_episodes", &eval_episodes, "greedy evaluation episodes at the end").min(0);
  schema.add("checkpoint_interval", &checkpoint_interval, "agent steps between writes of checkpoints/latest").min(1);
  schema.add("checkpoint_replay", &checkpoint_replay, "DQN family: checkpoints hold the replay buffer (exact resume)");
  schema.add("eval_interval", &eval_interval, "agent steps between evaluations that keep checkpoints/best (0: none)")
      .min(0);
  schema.add("eval_periodic_episodes", &eval_periodic_episodes, "greedy episodes per periodic evaluation").min(1);
  schema.section("dqn", &dqn, "DQN-family settings (dqn, double-dqn, dueling-dqn, iv-dqn)");
  schema.section("ac", &ac, "actor-critic settings (a2c, ppo, iv-a2c, iv-ppo)");
}

void TrainConfig::apply_algorithm() {
  // Every switch follows from algo alone, whatever a preset or file said.
  dqn.double_q = algo == "double-dqn";
  dqn.dueling = algo == "dueling-dqn";
  dqn.innate = algo == "iv-dqn";
  if (!is_dqn_family(algo)) {
    ac.method = algorithm_family(algo);
    ac.innate = algo == "iv-a2c" || algo == "iv-ppo";
  }
}

namespace {
// The switches apply_algorithm sets from algo, and the algorithm each one asks for.
struct ImpliedSwitch {
  const char* key;
  const char* algo_when_true;
};
constexpr ImpliedSwitch kImpliedSwitches[] = {
    {"dqn.double_q", "double-dqn"}, {"dqn.dueling", "dueling-dqn"},    {"dqn.innate", "iv-dqn"},
    {"ac.method", "a2c or ppo"},    {"ac.innate", "iv-a2c or iv-ppo"},
};

bool is_any(const std::string& key, std::initializer_list<const char*> keys) {
  return std::any_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; });
}

// Why `key`, a setting of the run's own section, does nothing in this config ("" when it applies).
std::string inert_because(const TrainConfig& config, const std::string& key) {
  const bool pixels = envs::is_scenario(config.env);
  if (is_any(key, {"ac.epochs", "ac.minibatches", "ac.clip_range", "ac.clip_range_vf", "ac.normalize_advantage"}) &&
      config.ac.method != "ppo") {
    return fmt::format("a PPO setting, and --algo {} is A2C", config.algo);
  }
  if (key == "ac.novelty_lr" && config.ac.novelty == 0)
    return "the novelty predictor's, and ac.novelty is 0 (no bonus)";
  if (key == "ac.anneal_ent_coef" && config.ac.anneal_ent_coef && config.ac.ent_coef == 0) {
    return "annealing ac.ent_coef, which is 0";
  }
  if (key == "dqn.tau" && config.dqn.target_update != "soft") return "the soft target update's, and it is hard";
  if (key == "dqn.target_update_interval" && config.dqn.target_update == "soft") {
    return "the hard target copies', and dqn.target_update is soft";
  }
  if (key == "dqn.epsilon_fraction" && config.dqn.epsilon_schedule != "steps") {
    return "the steps schedule's, and dqn.epsilon_schedule is episodes";
  }
  if (key == "dqn.epsilon_episodes" && config.dqn.epsilon_schedule != "episodes") {
    return "the episodes schedule's, and dqn.epsilon_schedule is steps";
  }
  const bool innate = is_dqn_family(config.algo) ? config.dqn.innate : config.ac.innate;
  if (is_any(key, {"ac.needs_lr", "ac.needs_coef"}) && !config.ac.innate) {
    return fmt::format("the needs head's, and --algo {} has none (only IV-A2C and IV-PPO do)", config.algo);
  }
  if (key == "ac.rmsprop_alpha" && config.ac.optimizer != "rmsprop") {
    return fmt::format("RMSprop's, and ac.optimizer is {}", config.ac.optimizer);
  }
  if (is_any(key, {"ac.reward", "ac.fixed_weight", "dqn.reward", "dqn.fixed_weight"}) && innate) {
    return fmt::format("the baselines' reward, and --algo {} weighs the utilities by its needs", config.algo);
  }
  if ((key == "ac.fixed_weight" && config.ac.reward == "native") ||
      (key == "dqn.fixed_weight" && config.dqn.reward == "native")) {
    return "the fixed weights', and the reward is the native one";
  }
  if (key == "checkpoint_replay" && !is_dqn_family(config.algo)) {
    return fmt::format("the replay buffer's, and --algo {} has none", config.algo);
  }
  if (key == "eval_periodic_episodes" && config.eval_interval == 0) {
    return "the periodic evaluations', and eval_interval is 0 (none)";
  }
  if (is_any(key, {"ac.cnn", "dqn.cnn"}) && !pixels) {
    return fmt::format("a pixel encoder's, and {}'s observations are vectors", config.env.name);
  }
  if (is_any(key, {"ac.mlp_hidden", "dqn.mlp_hidden"}) && pixels) {
    return "the vector encoder's, and a scenario's observations are pixels";
  }
  return "";
}

}  // namespace

void check_settings_apply(const TrainConfig& config, const ConfigSchema& schema) {
  const bool dqn = is_dqn_family(config.algo);
  for (const AssignedField& field : assigned_fields(schema)) {
    const auto starts = [&](const char* prefix) { return field.key.rfind(prefix, 0) == 0; };
    std::string why;
    for (const ImpliedSwitch& implied : kImpliedSwitches) {
      if (field.key == implied.key) {
        throw ConfigError(
            fmt::format("{}: {} is set by --algo (it would silently train another algorithm); remove "
                        "it and choose --algo {} instead",
                        field.source, field.key, implied.algo_when_true));
      }
    }
    if (starts("dqn.") && !dqn) {
      why = fmt::format("a DQN-family setting, and --algo {} is an actor-critic (its settings are under ac.)",
                        config.algo);
    } else if (starts("ac.") && dqn) {
      why = fmt::format("an actor-critic setting, and --algo {} is of the DQN family (its settings are under dqn.)",
                        config.algo);
    } else if (starts("env.")) {
      why = envs::inert_env_setting(config.env, field.key.substr(4));
    } else {
      why = inert_because(config, field.key);
    }
    if (!why.empty()) {
      throw ConfigError(fmt::format("{}: {} is {}; it would be ignored, so remove it", field.source, field.key, why));
    }
  }
  check_update_sizes(config, schema);
}

namespace {

// A config's settings as "dotted.key: value" lines in schema order (values only: no doc comments, so rewording
// a doc line changes nothing), without the top-level keys in `ignored` and without the settings this config
// does not use (the other algorithm family's section, env settings of another kind of env), so a default that
// changed there since the run started does not block its resume.
std::vector<std::string> comparable_lines(const std::string& yaml, const std::string& source,
                                          const std::vector<std::string>& ignored) {
  TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  load_yaml_string(yaml, source, schema);
  const bool dqn = is_dqn_family(config.algo);
  std::vector<std::string> lines;
  std::vector<std::pair<std::size_t, std::string>> sections;  // (indent, name) of the open mappings
  std::istringstream in(to_plain_yaml(schema));
  for (std::string line; std::getline(in, line);) {
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos) continue;
    while (!sections.empty() && sections.back().first >= indent) sections.pop_back();
    const std::string text = line.substr(indent);
    const std::size_t colon = text.find(':');
    std::string key;
    for (const auto& [depth, name] : sections) key += name + ".";
    key += text.substr(0, colon);
    if (colon + 1 == text.size()) {  // a mapping opens
      sections.emplace_back(indent, text.substr(0, colon));
      continue;
    }
    const auto starts = [&](const char* prefix) { return key.rfind(prefix, 0) == 0; };
    const bool top_ignored = std::find(ignored.begin(), ignored.end(), key) != ignored.end();
    const bool unused = (starts("ac.") && dqn) || (starts("dqn.") && !dqn) ||
                        (starts("env.") && !envs::inert_env_setting(config.env, key.substr(4)).empty());
    // A key the text lacks (a file of a version before the key existed) takes its default, which new keys
    // keep at the behaviour before them: committed runs of earlier builds still match their grids.
    if (!top_ignored && !unused) lines.push_back(key + text.substr(colon));
  }
  return lines;
}

}  // namespace

std::optional<ConfigDifference> config_difference(const std::string& stored, const std::string& stored_source,
                                                  const std::string& now, const std::string& now_source,
                                                  const std::vector<std::string>& ignored) {
  const std::vector<std::string> a = comparable_lines(stored, stored_source, ignored);
  const std::vector<std::string> b = comparable_lines(now, now_source, ignored);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string was = i < a.size() ? a[i] : "";
    const std::string is = i < b.size() ? b[i] : "";
    if (was != is) return ConfigDifference{was, is};
  }
  return std::nullopt;
}

}  // namespace ivrl::agents
