// ivrl-bench: repeatable throughput measurements. `ivrl-bench env` steps a VectorEnv under random actions
// and reports the median agent steps/s and frames/s of several timed repetitions.

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/json_writer.h"
#include "core/progress.h"
#include "envs/registry.h"
#include "envs/throughput.h"
#include "tools/cli.h"
#include "tools/env_flags.h"

namespace {

using namespace ivrl;

struct EnvBenchConfig {
  envs::EnvConfig env;             ///< which env
  int num_envs = 1;                ///< envs in the VectorEnv
  int threads = 1;                 ///< threads stepping them
  std::int64_t steps = 1'000'000;  ///< agent steps per timed repetition
  int repeats = 5;                 ///< timed repetitions (median reported)
  std::uint64_t seed = 0;          ///< seed of envs and random actions

  void describe(ConfigSchema& schema) {
    schema.section("env", &env, "the environment");
    schema.add("num_envs", &num_envs, "envs stepped together").min(1).max(65536);
    schema.add("threads", &threads, "threads stepping the envs, the caller's included").min(1).max(1024);
    schema.add("steps", &steps, "agent steps per timed repetition").min(1);
    schema.add("repeats", &repeats, "timed repetitions; the median is reported").min(1).max(1000);
    schema.add("seed", &seed, "seed of the envs and of the random actions");
  }
};

/// Command-line text of the flags, applied over the config in a fixed order.
struct EnvBenchFlags {
  tools::EnvFlags env;
  std::string num_envs, threads, steps, repeats, seed, json, config;
  std::vector<std::string> sets;
};

void add_env_command(CLI::App& app, EnvBenchFlags& flags) {
  CLI::App* env = app.add_subcommand("env", "steps a VectorEnv under uniformly random actions");
  flags.env.add_to(*env, false);
  env->add_option("--num-envs", flags.num_envs, "envs stepped together (default 1)");
  env->add_option("--threads", flags.threads, "threads stepping them, the caller's included (default 1)");
  env->add_option("--steps", flags.steps, "agent steps per timed repetition (default 1000000)");
  env->add_option("--repeats", flags.repeats, "timed repetitions, median reported (default 5)");
  env->add_option("--seed", flags.seed, "seed (default 0)");
  env->add_option("--config", flags.config, "YAML file overlaid on the defaults");
  env->add_option("--set", flags.sets, "key=value override, applied last (repeatable)");
  env->add_option("--json", flags.json, "write the results to this JSON file");
}

/// A flag whose text, when given, sets one config key.
struct FlagBinding {
  const std::string* text;
  const char* flag;
  const char* key;
};

/// Overlays, in order: the --config file, the flags, then every --set.
void apply_flags(ConfigSchema& schema, const EnvBenchFlags& flags) {
  if (!flags.config.empty()) load_yaml_file(flags.config, schema);
  flags.env.apply(schema, "env");
  const FlagBinding bindings[] = {{&flags.num_envs, "--num-envs", "num_envs"},
                                  {&flags.threads, "--threads", "threads"},
                                  {&flags.steps, "--steps", "steps"},
                                  {&flags.repeats, "--repeats", "repeats"},
                                  {&flags.seed, "--seed", "seed"}};
  for (const FlagBinding& binding : bindings) {
    if (!binding.text->empty()) {
      set_field(schema, binding.key, *binding.text, fmt::format("{} {}", binding.flag, *binding.text));
    }
  }
  for (const std::string& assignment : flags.sets) apply_override(schema, assignment);
}

int bench_env(const EnvBenchFlags& flags) {
  EnvBenchConfig config;
  ConfigSchema schema;
  config.describe(schema);
  apply_flags(schema, flags);
  if (config.threads > config.num_envs) {
    throw UsageError(fmt::format("--threads {}: more threads than envs ({}); use at most --threads {}", config.threads,
                                 config.num_envs, config.num_envs));
  }
  envs::VectorEnv env(envs::make_env_factory(config.env),
                      envs::VectorEnvOptions{config.num_envs, config.threads, config.seed});
  flags.env.check_applicable(env.spec());

  const envs::ThroughputResult result =
      envs::measure_throughput(env, envs::ThroughputOptions{config.steps, config.repeats, config.seed});
  fmt::print(
      "{} x{} envs, {} thread{}, frame skip {}: {} agent steps/s, {} frames/s "
      "(median of {}; min {}, max {}; {} episodes)\n",
      env.spec().name, config.num_envs, config.threads, config.threads == 1 ? "" : "s", env.spec().frame_skip,
      format_count(std::llround(result.agent_steps_per_s)), format_count(std::llround(result.frames_per_s)),
      config.repeats, format_count(std::llround(result.min_agent_steps_per_s)),
      format_count(std::llround(result.max_agent_steps_per_s)), format_count(result.episodes));
  if (!flags.json.empty()) {
    JsonObject json;
    json.add("env", env.spec().name)
        .add("num_envs", config.num_envs)
        .add("threads", config.threads)
        .add("frame_skip", env.spec().frame_skip)
        .add("steps_per_repeat", static_cast<double>(config.steps))
        .add("repeats", config.repeats)
        .add("agent_steps_per_s", result.agent_steps_per_s)
        .add("frames_per_s", result.frames_per_s)
        .add("agent_steps_per_s_min", result.min_agent_steps_per_s)
        .add("agent_steps_per_s_max", result.max_agent_steps_per_s)
        .add("episodes", static_cast<double>(result.episodes));
    json.write(flags.json);
  }
  return kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-bench", [&] {
    CLI::App app("ivrl-bench: repeatable throughput measurements", "ivrl-bench");
    app.require_subcommand(1);
    EnvBenchFlags flags;
    add_env_command(app, flags);
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    return bench_env(flags);
  });
}
