#include "agents/checkpoint.h"

#include <unistd.h>

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "agents/state_archive.h"
#include "core/config.h"
#include "core/crc32c.h"
#include "core/error.h"
#include "core/files.h"
#include "core/memory.h"
#include "core/open_directory.h"

namespace ivrl::agents {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxRankStates = 4095;  // ranks of a world (distributed.cpp's bound) less rank 0

std::string rank_state_name(std::size_t rank) {
  return fmt::format("state-rank{}.pt", rank);
}

}  // namespace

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
  schema.add("config_bytes", &config_bytes, "size of config.yaml in bytes").min(0);
  schema.add("config_crc32c", &config_crc32c, "CRC-32C of config.yaml");
  schema.add("scenario_bytes", &scenario_bytes, "size of scenario.yaml in bytes (0: none)").min(0);
  schema.add("scenario_crc32c", &scenario_crc32c, "CRC-32C of scenario.yaml");
  schema.add("eval_score", &eval_score, "best: the periodic evaluation's mean greedy score that chose it");
  schema.add("world_size", &world_size, "data-parallel ranks whose states it holds").min(1).max(kMaxRankStates + 1);
  schema.add("rank_state_bytes", &rank_state_bytes, "sizes of state-rank<r>.pt, r = 1 .. world_size - 1")
      .max_items(kMaxRankStates);
  schema.add("rank_state_crc32c", &rank_state_crc32c, "their CRC-32Cs").max_items(kMaxRankStates);
}

void CheckpointMeta::set_spec(const envs::EnvSpec& spec) {
  env = spec.name;
  obs_shape.assign(spec.obs_shape.begin(), spec.obs_shape.end());
  num_actions = spec.num_actions;
  utilities = spec.utility_names();
}

void write_checkpoint(const std::string& dir, TrainingLoop& loop, const CheckpointTexts& texts, CheckpointMeta meta,
                      const std::vector<std::string>& rank_states) {
  meta.world_size = static_cast<int>(rank_states.size()) + 1;
  meta.rank_state_bytes.clear();
  meta.rank_state_crc32c.clear();
  for (const std::string& s : rank_states) {
    meta.rank_state_bytes.push_back(static_cast<std::int64_t>(s.size()));
    meta.rank_state_crc32c.push_back(static_cast<std::int64_t>(crc32c(s)));
  }
  Archive archive;
  loop.save(archive);
  const std::string state = archive.to_bytes();
  meta.state_bytes = static_cast<std::int64_t>(state.size());
  meta.state_crc32c = crc32c(state);
  meta.config_bytes = static_cast<std::int64_t>(texts.config_yaml.size());
  meta.config_crc32c = crc32c(texts.config_yaml);
  meta.scenario_bytes = static_cast<std::int64_t>(texts.scenario_yaml.size());
  meta.scenario_crc32c = crc32c(texts.scenario_yaml);
  ConfigSchema schema;
  meta.describe(schema);

  // The checkpoint's folder (checkpoints/) is reached from its parent without following a link and held
  // open: one swapped for a link while the state is written cannot redirect the files or the removals.
  const fs::path target(dir);
  const fs::path folder_path = target.parent_path();
  const OpenDirectory folder =
      folder_path.empty() ? OpenDirectory(".", "", false)
                          : OpenDirectory(folder_path.has_parent_path() ? folder_path.parent_path().string() : ".",
                                          folder_path.filename().string(), /*create=*/true);
  const std::string name = target.filename().string();
  const std::string staged = fmt::format("{}.tmp-{}", name, ::getpid());
  folder.remove_tree(staged);  // a leftover of this pid's earlier, killed, life
  bool created = false;        // only this process's staging directory is removed on failure
  try {
    // Made here, exclusively: a directory or link planted at the staging name since the removal is not used.
    const OpenDirectory files = folder.create_child(staged);
    created = true;
    files.write_new_file("state.pt", state);
    for (std::size_t r = 0; r < rank_states.size(); ++r) files.write_new_file(rank_state_name(r + 1), rank_states[r]);
    files.write_new_file("config.yaml", texts.config_yaml);
    if (!texts.scenario_yaml.empty()) files.write_new_file("scenario.yaml", texts.scenario_yaml);
    files.write_new_file("meta.yaml", to_yaml(schema));  // last: its presence marks a whole checkpoint
    folder.replace_child(staged, name);
  } catch (...) {
    if (created) folder.remove_tree(staged);
    throw;
  }
}

CheckpointMeta read_checkpoint_meta(const std::string& dir) {
  if (!fs::is_directory(dir)) throw CheckpointError(fmt::format("{}: no checkpoint there", dir));
  const std::string meta_path = dir + "/meta.yaml";
  if (!fs::exists(fs::symlink_status(meta_path))) {
    throw CheckpointError(fmt::format("{}: missing; the checkpoint is incomplete (use another one)", meta_path));
  }
  CheckpointMeta meta;
  ConfigSchema schema;
  meta.describe(schema);
  try {
    load_yaml_string(read_file(meta_path, 1 << 20), meta_path, schema);
  } catch (const Error& e) {
    throw CheckpointError(fmt::format("{} (the checkpoint is corrupted)", e.what()));
  }
  const std::vector<std::string> required = {"state_bytes",   "state_crc32c",   "config_bytes",
                                             "config_crc32c", "scenario_bytes", "scenario_crc32c"};
  const std::vector<AssignedField> present = assigned_fields(schema);
  for (const std::string& key : required) {
    const bool found =
        std::any_of(present.begin(), present.end(), [&](const AssignedField& f) { return f.key == key; });
    if (!found) {
      throw CheckpointError(
          fmt::format("{}: has no {}; the checkpoint is incomplete or from an older ivrl (use "
                      "another one or start a new run)",
                      meta_path, key));
    }
  }
  return meta;
}

namespace {

// The bytes of checkpoint file `name` once they match the size and checksum meta.yaml records for it.
std::string read_verified(const std::string& dir, const std::string& name, std::int64_t bytes, std::uint64_t crc) {
  const std::string path = dir + "/" + name;
  std::error_code error;
  if (!fs::exists(fs::symlink_status(path))) {
    throw CheckpointError(fmt::format("{}: missing; the checkpoint is incomplete (use another one)", path));
  }
  if (!fs::is_regular_file(fs::symlink_status(path))) {
    throw CheckpointError(fmt::format("{}: is not a regular file; the checkpoint is damaged (use another one)", path));
  }
  const auto size = static_cast<std::int64_t>(fs::file_size(path, error));
  if (error || size != bytes) {
    throw CheckpointError(
        fmt::format("{}: {} bytes where meta.yaml records {}; the checkpoint is truncated or "
                    "corrupted (use another one)",
                    path, size, bytes));
  }
  if (static_cast<std::uint64_t>(bytes) > available_memory_bytes()) {
    throw CheckpointError(
        fmt::format("{}: {} do not fit in the {} of memory available", path,
                    format_bytes(static_cast<std::uint64_t>(bytes)), format_bytes(available_memory_bytes())),
        kExitFailure);
  }
  std::string text;
  try {
    text = read_file(path, static_cast<std::size_t>(bytes));
  } catch (const IoError& e) {
    throw CheckpointError(e.what());
  }
  if (crc32c(text) != crc) {
    throw CheckpointError(
        fmt::format("{}: checksum mismatch; the checkpoint is corrupted or was edited (use another "
                    "one)",
                    path));
  }
  return text;
}

// The checkpoint's config.yaml and scenario.yaml, verified against `meta`.
CheckpointTexts read_verified_texts(const std::string& dir, const CheckpointMeta& meta) {
  CheckpointTexts texts;
  texts.config_yaml = read_verified(dir, "config.yaml", meta.config_bytes, meta.config_crc32c);
  if (meta.scenario_bytes > 0) {
    texts.scenario_yaml = read_verified(dir, "scenario.yaml", meta.scenario_bytes, meta.scenario_crc32c);
  }
  return texts;
}

// meta.yaml's bytes, or "" when it cannot be read.
std::string meta_bytes(const std::string& dir) {
  try {
    return read_file(dir + "/meta.yaml", kMaxConfigFileBytes);
  } catch (const Error&) {
    return "";
  }
}

// Reads checkpoint `dir`'s meta into `meta`, verifies its texts and returns state.pt's verified bytes. A live
// run swaps its `latest` for a new checkpoint in one rename while another process reads it (ivrl-eval on a
// run in training), so a meta.yaml read from one checkpoint and a state.pt from the next would look damaged:
// when the check fails and meta.yaml has changed meanwhile, the checkpoint is read again (at most 3 times).
std::string read_verified_state(const std::string& dir, CheckpointMeta& meta, CheckpointTexts* texts) {
  for (int attempt = 1;; ++attempt) {
    const std::string before = meta_bytes(dir);
    try {
      meta = read_checkpoint_meta(dir);
      CheckpointTexts verified = read_verified_texts(dir, meta);
      std::string state = read_verified(dir, "state.pt", meta.state_bytes, meta.state_crc32c);
      if (texts != nullptr) *texts = std::move(verified);
      return state;
    } catch (const CheckpointError&) {
      if (attempt == 3 || meta_bytes(dir) == before) throw;
    }
  }
}

}  // namespace

CheckpointMeta verify_checkpoint(const std::string& dir) {
  CheckpointMeta meta;
  read_verified_state(dir, meta, nullptr);
  read_rank_states(dir, meta);
  return meta;
}

std::vector<std::string> read_rank_states(const std::string& dir, const CheckpointMeta& meta) {
  const auto others = static_cast<std::size_t>(meta.world_size - 1);
  if (meta.rank_state_bytes.size() != others || meta.rank_state_crc32c.size() != others) {
    throw CheckpointError(
        fmt::format("{}/meta.yaml: world_size {} but {} rank_state_bytes and {} rank_state_crc32c; "
                    "the checkpoint is corrupted (use another one)",
                    dir, meta.world_size, meta.rank_state_bytes.size(), meta.rank_state_crc32c.size()));
  }
  std::vector<std::string> states;
  for (std::size_t r = 0; r < others; ++r) {
    states.push_back(read_verified(dir, rank_state_name(r + 1), meta.rank_state_bytes[r],
                                   static_cast<std::uint64_t>(meta.rank_state_crc32c[r])));
  }
  return states;
}

CheckpointMeta open_checkpoint(const std::string& dir, Archive& archive, CheckpointTexts* texts) {
  CheckpointMeta meta;
  const std::string state = read_verified_state(dir, meta, texts);
  try {
    archive = Archive::from_bytes(state);
  } catch (const Error& e) {
    throw CheckpointError(fmt::format("{}/state.pt: {} (use another checkpoint)", dir, e.what()));
  }
  return meta;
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

namespace {

// Loads `archive` (read from `path`) into `loop`; what does not fit becomes a CheckpointError naming `path`.
void load_into(TrainingLoop& loop, const Archive& archive, const std::string& path) {
  try {
    loop.load(archive);
  } catch (const Error& e) {
    throw CheckpointError(fmt::format("{}: does not fit this run ({}); use a new --run-dir", path, e.what()));
  } catch (const std::exception& e) {
    throw CheckpointError(fmt::format("{}: does not fit this run ({}); use a new --run-dir", path, first_line(e)));
  }
}

}  // namespace

CheckpointMeta load_checkpoint(const std::string& dir, TrainingLoop& loop, const std::string& algo,
                               const envs::EnvSpec& spec, CheckpointTexts* texts) {
  Archive archive;
  const CheckpointMeta meta = open_checkpoint(dir, archive, texts);
  check_matches(dir, meta, algo, spec);
  load_into(loop, archive, dir + "/state.pt");
  return meta;
}

void load_rank_state(const std::string& dir, int rank, const std::string& bytes, TrainingLoop& loop) {
  const std::string path = dir + "/" + rank_state_name(static_cast<std::size_t>(rank));
  Archive archive;
  try {
    archive = Archive::from_bytes(bytes);
  } catch (const Error& e) {
    throw CheckpointError(fmt::format("{}: {} (use another checkpoint)", path, e.what()));
  }
  load_into(loop, archive, path);
}

}  // namespace ivrl::agents
