#include "agents/checkpoint.h"

#include <unistd.h>

#include <fmt/format.h>
#include <torch/torch.h>

#include <filesystem>
#include <sstream>

#include "core/config.h"
#include "core/crc32c.h"
#include "core/error.h"
#include "core/files.h"

namespace ivrl::agents {

namespace fs = std::filesystem;

void CheckpointMeta::describe(ConfigSchema& schema) {
  schema.add("version", &version, "the ivrl version that wrote the checkpoint");
  schema.add("algo", &algo, "the algorithm");
  schema.add("env", &env, "the environment's name");
  schema.add("obs_shape", &obs_shape, "the env's observation shape");
  schema.add("num_actions", &num_actions, "the env's number of actions").min(0);
  schema.add("utilities", &utilities, "the env's utility names");
  schema.add("steps", &steps, "agent steps done").min(0);
  schema.add("state_bytes", &state_bytes, "size of state.pt in bytes").min(0);
  schema.add("state_crc32c", &state_crc32c, "CRC-32C of state.pt");
  schema.add("eval_score", &eval_score, "best: the periodic evaluation's mean greedy score that chose it");
}

void CheckpointMeta::set_spec(const envs::EnvSpec& spec) {
  env = spec.name;
  obs_shape.assign(spec.obs_shape.begin(), spec.obs_shape.end());
  num_actions = spec.num_actions;
  utilities = spec.utility_names();
}

void write_checkpoint(const std::string& dir, TrainingLoop& loop, const std::string& config_yaml, CheckpointMeta meta) {
  torch::serialize::OutputArchive archive;
  loop.save(archive);
  std::ostringstream bytes;
  archive.save_to(bytes);
  const std::string state = bytes.str();
  meta.state_bytes = static_cast<std::int64_t>(state.size());
  meta.state_crc32c = crc32c(state);
  ConfigSchema schema;
  meta.describe(schema);

  const std::string staged = fmt::format("{}.tmp-{}", dir, ::getpid());
  std::error_code ignored;
  fs::remove_all(staged, ignored);
  try {
    fs::create_directories(staged);
    write_file_synced(staged + "/state.pt", state);
    write_file_synced(staged + "/config.yaml", config_yaml);
    write_file_synced(staged + "/meta.yaml", to_yaml(schema));  // last: its presence marks a whole checkpoint
    replace_directory(staged, dir);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(staged, ignored);
    throw IoError(fmt::format("{}: cannot write the checkpoint: {}", dir, e.code().message()));
  } catch (...) {
    fs::remove_all(staged, ignored);
    throw;
  }
}

CheckpointMeta read_checkpoint_meta(const std::string& dir) {
  if (!fs::is_directory(dir)) throw CheckpointError(fmt::format("{}: no checkpoint there", dir));
  const std::string meta_path = dir + "/meta.yaml";
  if (!fs::exists(meta_path)) {
    throw CheckpointError(fmt::format("{}: missing; the checkpoint is incomplete (use another one)", meta_path));
  }
  CheckpointMeta meta;
  ConfigSchema schema;
  meta.describe(schema);
  try {
    load_yaml_file(meta_path, schema);
  } catch (const Error& e) {
    throw CheckpointError(fmt::format("{} (the checkpoint is corrupted)", e.what()));
  }
  return meta;
}

namespace {

// Reads checkpoint `dir`'s meta into `meta` and returns state.pt's bytes once they match its size and checksum.
std::string read_verified_state(const std::string& dir, CheckpointMeta& meta) {
  meta = read_checkpoint_meta(dir);
  const std::string state_path = dir + "/state.pt";
  if (!fs::exists(state_path))
    throw CheckpointError(fmt::format("{}: missing; the checkpoint is incomplete", state_path));
  const auto size = static_cast<std::int64_t>(fs::file_size(state_path));
  if (size != meta.state_bytes) {
    throw CheckpointError(
        fmt::format("{}: {} bytes where meta.yaml records {}; the checkpoint is truncated or "
                    "corrupted (use another one)",
                    state_path, size, meta.state_bytes));
  }
  std::string state = read_file(state_path);
  if (crc32c(state) != meta.state_crc32c) {
    throw CheckpointError(
        fmt::format("{}: checksum mismatch; the checkpoint is corrupted (use another one)", state_path));
  }
  if (!fs::exists(dir + "/config.yaml")) {
    throw CheckpointError(fmt::format("{}/config.yaml: missing; the checkpoint is incomplete", dir));
  }
  return state;
}

}  // namespace

CheckpointMeta verify_checkpoint(const std::string& dir) {
  CheckpointMeta meta;
  read_verified_state(dir, meta);
  return meta;
}

CheckpointMeta open_checkpoint(const std::string& dir, torch::Device device, torch::serialize::InputArchive& archive) {
  CheckpointMeta meta;
  std::istringstream state(read_verified_state(dir, meta));
  try {
    archive.load_from(state, device);
  } catch (const c10::Error& e) {
    const std::string what = e.what();
    throw CheckpointError(fmt::format("{}/state.pt: cannot be read ({})", dir, what.substr(0, what.find('\n'))));
  }
  return meta;
}

std::string checkpoint_config(const std::string& dir) {
  return read_file(dir + "/config.yaml");
}

void check_matches(const std::string& dir, const CheckpointMeta& meta, const std::string& algo,
                   const envs::EnvSpec& spec) {
  if (meta.algo != algo || meta.env != spec.name) {
    throw CheckpointError(
        fmt::format("{}: a checkpoint of {} on {}, not of {} on {}; use the matching run "
                    "directory or a new --run-dir",
                    dir, meta.algo, meta.env, algo, spec.name));
  }
  CheckpointMeta now;
  now.set_spec(spec);
  if (meta.obs_shape != now.obs_shape || meta.num_actions != now.num_actions || meta.utilities != now.utilities) {
    throw CheckpointError(
        fmt::format("{}: written for {} with observations [{}], {} actions and utilities [{}]; "
                    "the env now has [{}], {} actions, [{}] (did the scenario or its config change?)",
                    dir, meta.env, fmt::join(meta.obs_shape, ", "), meta.num_actions, fmt::join(meta.utilities, ", "),
                    fmt::join(now.obs_shape, ", "), now.num_actions, fmt::join(now.utilities, ", ")));
  }
}

CheckpointMeta load_checkpoint(const std::string& dir, TrainingLoop& loop, const std::string& algo,
                               const envs::EnvSpec& spec) {
  torch::serialize::InputArchive archive;
  const CheckpointMeta meta = open_checkpoint(dir, torch::kCPU, archive);
  check_matches(dir, meta, algo, spec);
  try {
    loop.load(archive);
  } catch (const c10::Error& e) {
    const std::string what = e.what();
    throw CheckpointError(fmt::format("{}/state.pt: does not fit this run ({}); use a new --run-dir", dir,
                                      what.substr(0, what.find('\n'))));
  }
  return meta;
}

}  // namespace ivrl::agents
