// ivrl-eval: loads a run's (or a checkpoint's) agent, rebuilds its env and network from the stored config
// (no flags to repeat), plays N episodes greedy or sampled from the policy (optionally ε-greedy on top), prints
// a table and writes the JSON; --video records the agent's view with a panel of its needs weights, utilities,
// score and actions.

#include <fmt/format.h>
#include <torch/torch.h>

#include <filesystem>
#include <memory>
#include <string>

#include "agents/evaluation.h"
#include "agents/policy.h"
#include "core/config.h"
#include "core/files.h"
#include "core/json_writer.h"
#include "core/rng.h"
#include "envs/agent_video.h"
#include "envs/mp4_file.h"
#include "networks/device.h"
#include "tools/cli.h"

namespace {

using namespace ivrl;
namespace fs = std::filesystem;

struct EvalConfig {
  std::string run, checkpoint, json, video, device = "auto", actions = "greedy";
  int episodes = 20;
  std::uint64_t seed = 0;
  double epsilon = 0;

  void describe(ConfigSchema& schema) {
    schema.add("episodes", &episodes, "episodes to play").min(1).max(1000000);
    schema.add("seed", &seed, "evaluation seed");
    schema.add("actions", &actions, "greedy (the most probable action) or sample (drawn from the policy)")
        .choices({"greedy", "sample"});
    schema.add("epsilon", &epsilon, "probability of a uniformly random action instead of the chosen one").min(0).max(1);
    schema.add("device", &device, "cpu, cuda or auto").choices({"cpu", "cuda", "auto"});
  }
};

/// The checkpoint to evaluate: --checkpoint as given, or the run's best, else its latest.
std::string checkpoint_dir(const EvalConfig& config) {
  if (!config.checkpoint.empty()) return config.checkpoint;
  if (!fs::is_directory(config.run)) throw UsageError(fmt::format("--run {}: no such run directory", config.run));
  for (const char* name : {"best", "latest"}) {
    const fs::path dir = fs::path(config.run) / "checkpoints" / name;
    if (fs::exists(dir)) return dir.string();
  }
  throw CheckpointError(
      fmt::format("--run {}: holds no checkpoints/best or checkpoints/latest; train it first "
                  "(ivrl-train writes them)",
                  config.run));
}

/// The run directory the evaluation reads from: --run, or the run whose checkpoints/ holds --checkpoint (its
/// marker there); "" for a checkpoint outside any run.
std::string run_of(const EvalConfig& config, const std::string& checkpoint) {
  if (!config.run.empty()) return config.run;
  fs::path path = fs::path(checkpoint).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();  // a trailing slash
  const fs::path parent = path.parent_path();
  if (parent.filename() != "checkpoints") return "";
  const fs::path run = parent.parent_path().empty() ? fs::path(".") : parent.parent_path();
  return fs::exists(fs::symlink_status(run / ".ivrl-run")) ? run.string() : "";
}

/// What an output must never replace: the checkpoint and, for a run, its own files (the event files too).
std::vector<std::string> protected_inputs(const std::string& checkpoint, const std::string& run) {
  std::vector<std::string> inputs = {checkpoint};
  if (run.empty()) return inputs;
  for (const char* name :
       {"checkpoints", "config.yaml", "scenario.yaml", "progress.csv", "model.pt", "eval.json", ".ivrl-run"}) {
    inputs.push_back((fs::path(run) / name).string());
  }
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(run, error)) {
    if (entry.path().filename().string().rfind("events.out.tfevents.", 0) == 0) inputs.push_back(entry.path().string());
  }
  return inputs;
}

int evaluate(const EvalConfig& config) {
  if (!config.json.empty()) check_output_path(config.json, "--json");
  if (!config.video.empty()) check_output_path(config.video, "--video");
  if (!config.video.empty()) envs::check_mp4_name(config.video, "--video");
  const torch::Device device = networks::resolve_device(config.device);
  networks::configure_torch(1);
  const std::string dir = checkpoint_dir(config);
  const std::vector<std::string> inputs = protected_inputs(dir, run_of(config, dir));
  if (!config.json.empty()) check_not_an_input(config.json, "--json", inputs);
  if (!config.video.empty()) check_not_an_input(config.video, "--video", inputs);
  if (!config.json.empty() && !config.video.empty()) check_distinct_outputs(config.json, config.video);
  agents::LoadedPolicy loaded = agents::load_policy(dir, device);
  const envs::EnvSpec& spec = loaded.spec;
  const agents::ActionChoice choice =
      config.actions == "sample" ? agents::ActionChoice::kSample : agents::ActionChoice::kGreedy;
  if (choice == agents::ActionChoice::kSample && !loaded.policy->stochastic()) {
    throw UsageError(
        fmt::format("--actions sample: {} has no action distribution to sample (the actor-critic "
                    "family has); use --actions greedy, with --epsilon for random actions",
                    loaded.config.algo));
  }
  fmt::print(stderr, "ivrl-eval: {} on {} from {}, device {}{}\n", loaded.config.algo, spec.name, dir, device.str(),
             config.device == "auto" ? " (auto)" : "");

  std::unique_ptr<envs::AgentVideoWriter> video;
  if (!config.video.empty()) {
    video = std::make_unique<envs::AgentVideoWriter>(config.video, spec, spec.frame_channels(), 35.0 / spec.frame_skip);
  }
  Rng rng(derive_seed(config.seed, "eval-epsilon"));
  agents::Acting last;
  const agents::PolicyFn policy = [&](const torch::Tensor& obs, const std::vector<std::uint8_t>& starts) {
    last = loaded.policy->act(obs, choice, starts);
    for (int& a : last.actions) {
      if (config.epsilon > 0 && rng.uniform() < config.epsilon) {
        a = static_cast<int>(rng.below(static_cast<std::uint32_t>(spec.num_actions)));
      }
    }
    return last.actions;
  };
  envs::AgentPanel panel;
  panel.episode = 1;
  const agents::StepObserver observer = [&](const envs::VectorEnv& env, const std::vector<std::uint8_t>& batch) {
    if (!video) return;
    const int k = spec.num_utilities();
    panel.weights.assign(last.weights.data_ptr<float>(), last.weights.data_ptr<float>() + k);
    panel.utilities.assign(env.utilities().data(), env.utilities().data() + k);
    panel.score += env.rewards()[0];
    panel.action = spec.action_names.at(static_cast<std::size_t>(last.actions[0]));
    ++panel.step;
    video->write(env.done(0) ? env.final_observation(0).data() : batch.data(), panel);
    if (env.done(0)) {
      panel = envs::AgentPanel{};
      panel.episode = static_cast<int>(env.episodes_started(0));
    }
  };
  StopSignals::install();  // Ctrl-C ends the episodes at once; the staged video is removed, nothing written
  const envs::EpisodeLog log =
      agents::evaluate_policy(policy, loaded.config.env, config.episodes, config.seed, observer);
  tools::throw_if_interrupted(fmt::format("{} of {} episodes", log.size(), config.episodes));

  const std::vector<envs::MetricSummary> summary = log.summarize();
  const std::string how = choice == agents::ActionChoice::kSample ? "sampled" : "greedy";
  fmt::print("{} on {}: {} episodes, {}, checkpoint {}\n", loaded.config.algo, spec.name, log.size(),
             config.epsilon > 0 ? fmt::format("{}, epsilon {}", how, config.epsilon) : how, dir);
  fmt::print("{:<14}{:>12}{:>12}\n", "metric", "mean", "std");
  for (const envs::MetricSummary& m : summary) fmt::print("{:<14}{:>12.3f}{:>12.3f}\n", m.name, m.mean, m.std);
  if (!config.json.empty()) {
    JsonObject json;
    json.add("algo", loaded.config.algo).add("env", spec.name).add("checkpoint", dir).add("actions", config.actions);
    json.add("epsilon", config.epsilon);
    for (const envs::MetricSummary& m : summary) json.add(m.name + "_mean", m.mean).add(m.name + "_std", m.std);
    json.add("episodes", static_cast<double>(log.size()));
    json.write(config.json);
  }
  if (video) {
    video->finish();
    fmt::print("video: {} ({} frames, {}x{})\n", config.video, video->frames(), video->width(), video->height());
  }
  return kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return ivrl::tools::run_tool("ivrl-eval", [&] {
    CLI::App app("ivrl-eval: evaluate a trained agent from its run directory or a checkpoint", "ivrl-eval");
    EvalConfig config;
    std::string episodes, seed, actions, epsilon, device;
    auto* run = app.add_option("--run", config.run, "run directory (uses checkpoints/best, else latest)");
    auto* checkpoint = app.add_option("--checkpoint", config.checkpoint, "a checkpoint directory");
    run->excludes(checkpoint);
    app.add_option("--episodes", episodes, "episodes to play (default 20)");
    app.add_option("--seed", seed, "evaluation seed (default 0)");
    app.add_option("--actions", actions, "greedy (default: the most probable action) or sample (from the policy)");
    app.add_option("--epsilon", epsilon, "probability of a random action instead (default 0)");
    app.add_option("--device", device, "cpu, cuda or auto (default)");
    app.add_option("--json", config.json, "write the summary to this JSON file");
    app.add_option("--video", config.video, "write an MP4 of the agent's view with its needs panel");
    if (const int code = ivrl::tools::parse_command_line(app, argc, argv); code >= 0) return code;
    if (config.run.empty() && config.checkpoint.empty()) {
      throw UsageError("give --run DIR or --checkpoint PATH; run 'ivrl-eval --help' for usage");
    }
    ConfigSchema schema;
    config.describe(schema);
    tools::apply_flag(schema, "episodes", "--episodes", episodes);
    tools::apply_flag(schema, "seed", "--seed", seed);
    tools::apply_flag(schema, "actions", "--actions", actions);
    tools::apply_flag(schema, "epsilon", "--epsilon", epsilon);
    tools::apply_flag(schema, "device", "--device", device);
    return evaluate(config);
  });
}
