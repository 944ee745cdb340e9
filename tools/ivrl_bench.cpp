// ivrl-bench: repeatable throughput measurements. `ivrl-bench env` steps a VectorEnv under random actions
// and reports the median agent steps/s and frames/s of several timed repetitions. `ivrl-bench train` times
// the torch pieces of a DQN update alone, or, with --algo and --env, a real training loop end to end: agent
// steps/s and the share of its time in env stepping, acting, the buffer and updates.

#include <malloc.h>

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "agents/run_memory.h"
#include "agents/training_loop.h"
#include "core/config.h"
#include "core/files.h"
#include "core/json_writer.h"
#include "core/memory.h"
#include "core/progress.h"
#include "core/statistics.h"
#include "envs/registry.h"
#include "envs/throughput.h"
#include "networks/device.h"
#include "networks/q_network.h"
#include "tools/cli.h"
#include "tools/env_flags.h"
#include "tools/openmp_policy.h"
#include "tools/train_flags.h"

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

/// Overlays, in order: the --config file, the flags, then every --set.
void apply_flags(ConfigSchema& schema, const EnvBenchFlags& flags) {
  if (!flags.config.empty()) load_yaml_file(flags.config, schema);
  flags.env.apply(schema, "env");
  tools::apply_flag(schema, "num_envs", "--num-envs", flags.num_envs);
  tools::apply_flag(schema, "threads", "--threads", flags.threads);
  tools::apply_flag(schema, "steps", "--steps", flags.steps);
  tools::apply_flag(schema, "repeats", "--repeats", flags.repeats);
  tools::apply_flag(schema, "seed", "--seed", flags.seed);
  for (const std::string& assignment : flags.sets) apply_override(schema, assignment);
}

// Throws UsageError naming --num-envs when the envs (their render buffers, frame stacks and batch slices, as
// a training run's estimate counts them) would not fit the memory available.
void check_env_memory(const EnvBenchConfig& bench) {
  agents::TrainConfig config;
  config.algo = "a2c";
  config.env = bench.env;
  config.num_envs = bench.num_envs;
  const envs::EnvSpec spec = envs::make_env_factory(bench.env)(0)->spec();
  const agents::MemoryEstimate estimate = agents::estimate_run_memory(config, spec);
  const std::uint64_t needed = estimate.process + estimate.envs;
  const std::uint64_t available = available_memory_bytes();
  if (needed > available) {
    throw UsageError(
        fmt::format("--num-envs {}: {} envs of {} would take about {}, more than the {} of memory "
                    "available; lower --num-envs or the render size (--resolution)",
                    bench.num_envs, bench.num_envs, spec.name, format_bytes(needed), format_bytes(available)));
  }
}

int bench_env(const EnvBenchFlags& flags) {
  if (!flags.json.empty()) check_output_path(flags.json, "--json");
  EnvBenchConfig config;
  ConfigSchema schema;
  config.describe(schema);
  apply_flags(schema, flags);
  if (config.threads > config.num_envs) {
    throw UsageError(fmt::format("--threads {}: more threads than envs ({}); use at most --threads {}", config.threads,
                                 config.num_envs, config.num_envs));
  }
  // The JSON never overwrites what the command reads: the config file or a scenario given as a file.
  if (!flags.json.empty()) check_not_an_input(flags.json, "--json", {flags.config, config.env.name});
  check_env_memory(config);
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
  if (config.threads > 1) {
    const FanOutChoice& choice = env.fan_out_choice();
    fmt::print("  steps on the pool or inline, whichever was faster: ending {}, {} probes, {} switches, {} undone\n",
               choice.fan_out() ? "on the pool" : "inline", choice.probes(), choice.switches(), choice.reverts());
  }
  if (!flags.json.empty()) {
    JsonObject json;
    json.add("env", env.spec().name)
        .add("num_envs", config.num_envs)
        .add("threads", config.threads)
        .add("frame_skip", env.spec().frame_skip)
        .add("steps_per_repeat", static_cast<double>(result.steps_per_repeat))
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

struct TrainBenchFlags {
  tools::TrainFlags loop;           ///< --algo, --env, ...: the end-to-end mode
  std::int64_t loop_steps = 20000;  ///< timed agent steps per repetition (end-to-end)
  std::int64_t warmup = 2000;       ///< agent steps before the timing starts (end-to-end)
  int loop_repeats = 3;             ///< repetitions (end-to-end)
  int batch = 256;
  int repeats = 20;
  int threads = 2;
  std::string cnn = "nature";
  int size = 84;
  int act_batch = 8;
  bool glibc_defaults = false;
  std::string json;
};

void add_train_command(CLI::App& app, TrainBenchFlags& flags) {
  CLI::App* train =
      app.add_subcommand("train", "times one Adam step, one CNN Q-network training step and one acting forward pass");
  train->add_option("--batch", flags.batch, "training batch size (default 256)")->check(CLI::Range(1, 65536));
  train->add_option("--repeats", flags.repeats, "timed repetitions, median reported (default 20)")
      ->check(CLI::Range(1, 100000));
  train->add_option("--threads", flags.threads, "torch threads (default 2)")->check(CLI::Range(1, 256));
  train->add_option("--cnn", flags.cnn, "encoder: nature (default) or light")
      ->check(CLI::IsMember(networks::cnn_names()));
  train->add_option("--size", flags.size, "input frames SIZExSIZE, 4 stacked (default 84)")
      ->check(CLI::Range(36, 1024));
  train->add_option("--act-batch", flags.act_batch, "observations per acting forward pass (default 8)")
      ->check(CLI::Range(1, 65536));
  train->add_flag("--glibc-defaults", flags.glibc_defaults,
                  "undo ivrl's allocator policy (glibc's default mmap/trim thresholds) to see what it saves");
  train->add_option("--json", flags.json, "write the results to this JSON file");
  flags.loop.add_to(*train, "", /*required=*/false);
  train->add_option("--loop-steps", flags.loop_steps, "with --algo: timed agent steps per repetition (default 20000)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  train->add_option("--warmup", flags.warmup, "with --algo: agent steps before the timing starts (default 2000)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
  train->add_option("--loop-repeats", flags.loop_repeats, "with --algo: repetitions, median reported (default 3)")
      ->check(CLI::Range(1, 1000));
}

double median_ms(const std::vector<double>& seconds) {
  return 1000.0 * median(seconds);
}

template <class Fn>
std::vector<double> time_runs(int repeats, Fn&& fn) {
  fn();  // warm-up
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const double start = steady_seconds();
    fn();
    seconds.push_back(steady_seconds() - start);
  }
  return seconds;
}

// Throws UsageError naming --size and --batch when the micro benchmark's network, its Adam state and its
// batches would not fit the memory available (estimated as a DQN run's network and update).
void check_micro_memory(const TrainBenchFlags& flags) {
  agents::TrainConfig config;
  config.algo = "dqn";
  config.dqn.cnn = flags.cnn;
  config.dqn.hidden = 512;
  config.dqn.trunk_fc = 0;
  config.dqn.batch_size = std::max(flags.batch, flags.act_batch);
  config.checkpoint_replay = false;
  envs::EnvSpec spec;
  spec.obs_type = envs::ObsType::kPixels;
  spec.obs_shape = {4, flags.size, flags.size};
  spec.frame_stack = 4;
  spec.num_actions = 8;
  spec.utilities.resize(1);
  agents::MemoryEstimate estimate = agents::estimate_run_memory(config, spec);
  estimate.envs = 0;
  estimate.buffer = 0;
  const std::uint64_t available = available_memory_bytes();
  if (estimate.total() > available) {
    throw UsageError(
        fmt::format("--size {} --batch {}: the {}-CNN Q-network and its batches would take about {}, more "
                    "than the {} of memory available; lower --size or --batch",
                    flags.size, flags.batch, flags.cnn, format_bytes(estimate.total()), format_bytes(available)));
  }
}

int bench_train(const TrainBenchFlags& flags) {
  if (!flags.json.empty()) check_output_path(flags.json, "--json");
  check_micro_memory(flags);
  if (flags.glibc_defaults) {
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    mallopt(M_TRIM_THRESHOLD, 128 * 1024);
  }
  networks::configure_torch(flags.threads);
  torch::manual_seed(0);
  networks::EncoderOptions encoder;
  encoder.obs_shape = {4, flags.size, flags.size};
  encoder.pixels = true;
  encoder.cnn = flags.cnn;
  networks::QNetwork net(networks::QNetworkOptions{encoder, 8, 512, false});
  std::int64_t parameters = 0;
  for (const auto& p : net->parameters()) parameters += p.numel();
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
  for (auto& p : net->parameters()) p.mutable_grad() = torch::randn_like(p);
  const double adam_ms = median_ms(time_runs(flags.repeats, [&] { adam.step(); }));

  const torch::Tensor obs = torch::randint(0, 256, {flags.batch, 4, flags.size, flags.size}, torch::kUInt8);
  const torch::Tensor actions = torch::randint(0, 8, {flags.batch, 1}, torch::kInt64);
  const torch::Tensor targets = torch::randn({flags.batch});
  const double step_ms = median_ms(time_runs(flags.repeats, [&] {
    adam.zero_grad();
    const torch::Tensor q = net->forward(obs).q.gather(1, actions).squeeze(1);
    torch::smooth_l1_loss(q, targets).backward();
    adam.step();
  }));
  const torch::Tensor act_obs = torch::randint(0, 256, {flags.act_batch, 4, flags.size, flags.size}, torch::kUInt8);
  const double act_ms = median_ms(time_runs(flags.repeats, [&] {
    torch::NoGradGuard no_grad;
    net->forward(act_obs).q.argmax(1);
  }));
  const double samples_per_s = 1000.0 * flags.batch / step_ms;
  fmt::print("{}-CNN Q-network on 4x{}x{}, {} parameters, {} torch threads{}:\n", flags.cnn, flags.size, flags.size,
             format_count(parameters), flags.threads,
             flags.glibc_defaults ? ", glibc default allocator thresholds" : "");
  fmt::print("  Adam step: {:.2f} ms (median of {})\n", adam_ms, flags.repeats);
  fmt::print(
      "  batch-{} training step (forward, Huber loss, backward, Adam): {:.1f} ms (median of {}), {:.0f} "
      "samples/s\n",
      flags.batch, step_ms, flags.repeats, samples_per_s);
  fmt::print("  batch-{} acting forward pass (no grad): {:.2f} ms (median of {})\n", flags.act_batch, act_ms,
             flags.repeats);
  if (!flags.json.empty()) {
    JsonObject json;
    json.add("parameters", static_cast<double>(parameters)).add("threads", flags.threads).add("batch", flags.batch);
    json.add("glibc_defaults", flags.glibc_defaults ? 1.0 : 0.0)
        .add("adam_step_ms", adam_ms)
        .add("train_step_ms", step_ms)
        .add("train_samples_per_s", samples_per_s)
        .add("act_batch", flags.act_batch)
        .add("act_forward_ms", act_ms);
    json.add("cnn", flags.cnn).add("size", flags.size);
    json.write(flags.json);
  }
  return kExitSuccess;
}

/// Throws UsageError for the first of `flags` given on `command`: a flag of the other mode of `ivrl-bench
/// train` would silently do nothing.
void reject_other_mode_flags(const CLI::App& command, const std::vector<const char*>& flags, const char* why) {
  for (const char* flag : flags) {
    if (command.count(flag) > 0) throw UsageError(fmt::format("{}: {}", flag, why));
  }
}

/// The mode of `ivrl-bench train` the flags ask for, after checking that no flag of the other mode is given.
bool end_to_end_mode(const CLI::App& train) {
  if (train.count("--algo") > 0) {
    reject_other_mode_flags(train,
                            {"--batch", "--repeats", "--threads", "--cnn", "--size", "--act-batch", "--glibc-defaults"},
                            "a flag of the micro-benchmarks (without --algo); end to end, use --loop-repeats and "
                            "--set torch_threads=N or --set dqn.cnn=light");
    return true;
  }
  reject_other_mode_flags(train,
                          {"--env", "--preset", "--config", "--seed", "--num-envs", "--device", "--set", "--loop-steps",
                           "--warmup", "--loop-repeats"},
                          "needs --algo (the end-to-end mode)");
  return false;
}

/// One end-to-end repetition: agent steps/s after the warm-up and where the time went.
struct LoopSample {
  std::int64_t steps = 0;  ///< agent steps timed: from the first safe point at or past the warm-up to the end
  double agent_steps_per_s = 0;
  agents::LoopTimes share;  ///< fractions of the timed wall time (total = 1)
  std::int64_t updates = 0;
};

LoopSample time_loop(const agents::TrainConfig& config, const envs::EnvSpec& spec, torch::Device device,
                     std::int64_t warmup) {
  const std::unique_ptr<agents::TrainingLoop> loop = agents::make_training_loop(config, spec, device);
  agents::LoopTimes start;
  std::int64_t start_steps = warmup == 0 ? 0 : -1;  // no warm-up: timed from the start
  std::int64_t start_updates = 0;
  agents::LoopHooks hooks;
  hooks.at_boundary = [&](std::int64_t steps) {
    if (start_steps < 0 && steps >= warmup) {
      start = loop->times();
      start_steps = steps;
      start_updates = loop->updates();
    }
    return true;
  };
  loop->run(hooks);
  const agents::LoopTimes end = loop->times();
  const double wall = end.total - start.total;
  LoopSample sample;
  sample.steps = start_steps < 0 ? 0 : loop->steps() - start_steps;
  if (sample.steps == 0) {
    throw Error("no agent steps were timed after the warm-up (the loop's safe points fell short)", kExitFailure);
  }
  sample.agent_steps_per_s = static_cast<double>(sample.steps) / wall;
  sample.share = agents::LoopTimes{(end.env - start.env) / wall, (end.act - start.act) / wall,
                                   (end.observe - start.observe) / wall, (end.update - start.update) / wall, 1.0};
  sample.updates = loop->updates() - start_updates;
  return sample;
}

int bench_loop(const TrainBenchFlags& flags) {
  if (!flags.json.empty()) check_output_path(flags.json, "--json");
  if (flags.loop.env.empty()) throw UsageError("--algo needs --env: the env to train on");
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  flags.loop.resolve(config, schema);
  if (!flags.json.empty()) check_not_an_input(flags.json, "--json", {flags.loop.config, config.env.name});
  for (const AssignedField& field : assigned_fields(schema)) {
    if (field.key == "steps") {
      throw UsageError(
          fmt::format("{}: ivrl-bench train runs --warmup + --loop-steps agent steps; remove it", field.source));
    }
  }
  config.steps = flags.warmup + flags.loop_steps;
  // Timing starts and stops at safe points (a vector step, or an actor-critic's whole rollout): fewer
  // --loop-steps than one period could time nothing.
  const std::int64_t period =
      static_cast<std::int64_t>(config.num_envs) * (agents::is_dqn_family(config.algo) ? 1 : config.ac.n_steps);
  if (flags.loop_steps < period) {
    throw UsageError(
        fmt::format("--loop-steps {}: fewer than the {} agent steps between the loop's safe points "
                    "(a vector step, or an actor-critic's rollout of ac.n_steps x num_envs); give "
                    "--loop-steps {} or more",
                    flags.loop_steps, period, period));
  }
  const torch::Device device = networks::resolve_device(config.device);
  networks::configure_torch(config.torch_threads);
  const envs::EnvSpec spec = envs::make_env_factory(config.env)(0)->spec();
  agents::check_run_memory(config, spec, available_memory_bytes());
  std::vector<double> rates, env, act, buffer, update, other;
  std::int64_t updates = 0, timed = 0;
  for (int r = 0; r < flags.loop_repeats; ++r) {
    const LoopSample s = time_loop(config, spec, device, flags.warmup);
    timed = s.steps;
    rates.push_back(s.agent_steps_per_s);
    env.push_back(s.share.env);
    act.push_back(s.share.act);
    buffer.push_back(s.share.observe);
    update.push_back(s.share.update);
    other.push_back(1.0 - s.share.env - s.share.act - s.share.observe - s.share.update);
    updates = s.updates;
  }
  fmt::print(
      "{} on {} ({} envs, {} env threads, {} torch threads, device {}): {} agent steps/s (median of {}; min {}, "
      "max {}; {} steps after {} of warm-up, {} updates)\n",
      config.algo, spec.name, config.num_envs, config.env_threads, config.torch_threads, device.str(),
      format_count(std::llround(median(rates))), flags.loop_repeats,
      format_count(std::llround(*std::min_element(rates.begin(), rates.end()))),
      format_count(std::llround(*std::max_element(rates.begin(), rates.end()))), format_count(timed),
      format_count(flags.warmup), format_count(updates));
  fmt::print("  time: env {:.1f}%, acting {:.1f}%, buffer {:.1f}%, update {:.1f}%, other {:.1f}% (medians)\n",
             100 * median(env), 100 * median(act), 100 * median(buffer), 100 * median(update), 100 * median(other));
  if (!flags.json.empty()) {
    JsonObject json;
    json.add("algo", config.algo).add("env", spec.name).add("num_envs", config.num_envs);
    json.add("env_threads", config.env_threads).add("torch_threads", config.torch_threads);
    json.add("steps_per_repeat", static_cast<double>(timed)).add("warmup", static_cast<double>(flags.warmup));
    json.add("repeats", flags.loop_repeats).add("updates_per_repeat", static_cast<double>(updates));
    json.add("agent_steps_per_s", median(rates));
    json.add("env_share", median(env)).add("act_share", median(act)).add("buffer_share", median(buffer));
    json.add("update_share", median(update)).add("other_share", median(other));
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
    TrainBenchFlags train_flags;
    add_env_command(app, flags);
    add_train_command(app, train_flags);
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    ivrl::tools::choose_openmp_wait_policy(argv);  // after --help and flag errors: no second LibTorch start
    if (const CLI::App* train = app.get_subcommand("train"); train->parsed()) {
      train_flags.loop.preset_named = train->count("--preset") > 0;
      return end_to_end_mode(*train) ? bench_loop(train_flags) : bench_train(train_flags);
    }
    return bench_env(flags);
  });
}
