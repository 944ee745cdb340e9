#pragma once
// Checkpoint directories (DIR/checkpoints/latest, best, nonfinite-step<N>): state.pt (a training loop's
// whole state; in a data-parallel world rank 0's, the other ranks' in state-rank<r>.pt), config.yaml (the
// resolved config), scenario.yaml (the scenario's text, for game envs) and meta.yaml (ivrl version, algo, env,
// steps, world size, and the size and CRC-32C of each of the other files). Written into a staging directory,
// flushed, then swapped into place in one atomic step, so a crash or a full disk never leaves a broken
// checkpoint. Reading verifies all of it.

#include <cstdint>
#include <string>
#include <vector>

#include "agents/archive.h"
#include "agents/training_loop.h"
#include "envs/env_spec.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::agents {

struct CheckpointMeta {
  std::string version;                          ///< the ivrl version that wrote it
  std::string algo;                             ///< TrainConfig::algo
  std::string env;                              ///< the env's name (EnvSpec::name)
  std::vector<std::int64_t> obs_shape;          ///< the EnvSpec's observation shape
  int num_actions = 0;                          ///< the EnvSpec's action count
  std::vector<std::string> utilities;           ///< the EnvSpec's utility names
  std::int64_t steps = 0;                       ///< agent steps done
  std::int64_t state_bytes = 0;                 ///< size of state.pt
  std::uint64_t state_crc32c = 0;               ///< CRC-32C of state.pt
  std::int64_t config_bytes = 0;                ///< size of config.yaml
  std::uint64_t config_crc32c = 0;              ///< CRC-32C of config.yaml
  std::int64_t scenario_bytes = 0;              ///< size of scenario.yaml (0: no scenario, e.g. CartPole)
  std::uint64_t scenario_crc32c = 0;            ///< CRC-32C of scenario.yaml
  double eval_score = 0;                        ///< best: the periodic evaluation's mean greedy score that chose it
  int world_size = 1;                           ///< data-parallel ranks whose states it holds (absent: 1)
  std::vector<std::int64_t> rank_state_bytes;   ///< sizes of state-rank<r>.pt, r = 1 .. world_size − 1
  std::vector<std::int64_t> rank_state_crc32c;  ///< their CRC-32Cs

  void describe(ConfigSchema& schema);
  /// Records `spec`'s interface (name, observation shape, actions, utilities).
  void set_spec(const envs::EnvSpec& spec);
};

/// What a checkpoint holds besides the loop's state.
struct CheckpointTexts {
  std::string config_yaml;    ///< the resolved config
  std::string scenario_yaml;  ///< the scenario's text ("" for envs without one)
};

/// Writes `loop`'s state with `texts` and `meta` (sizes and CRCs filled in) to `dir` atomically; in a world
/// of data-parallel ranks `rank_states` holds the serialized states (Archive::to_bytes) of ranks 1, 2, …,
/// written as state-rank<r>.pt. Throws IoError (exit 1 for a full disk); `dir` is then left as it was. `dir`'s
/// parent (checkpoints/) is created when missing, but not its grandparent: a run directory removed meanwhile is
/// not recreated.
void write_checkpoint(const std::string& dir, TrainingLoop& loop, const CheckpointTexts& texts, CheckpointMeta meta,
                      const std::vector<std::string>& rank_states = {});

/// The verified bytes of `dir`'s state-rank<r>.pt for r = 1 .. meta.world_size − 1. Throws CheckpointError.
std::vector<std::string> read_rank_states(const std::string& dir, const CheckpointMeta& meta);

/// Loads rank `rank`'s state, `bytes` as read_rank_states returned them from checkpoint `dir`, into `loop`.
/// Throws CheckpointError naming the file.
void load_rank_state(const std::string& dir, int rank, const std::string& bytes, TrainingLoop& loop);

/// Reads and verifies `dir`'s meta.yaml and the size and checksum of state.pt, config.yaml and scenario.yaml.
/// Throws CheckpointError naming the file and what is wrong (missing, truncated, corrupted, edited).
CheckpointMeta verify_checkpoint(const std::string& dir);

/// Reads `dir`'s meta.yaml alone (state.pt unchecked). Throws CheckpointError.
CheckpointMeta read_checkpoint_meta(const std::string& dir);

/// Verifies `dir` (as verify_checkpoint, reading state.pt once) and parses its state into `archive` (tensors
/// on the CPU). `texts`, when given, receives the verified config.yaml and scenario.yaml. Throws
/// CheckpointError.
CheckpointMeta open_checkpoint(const std::string& dir, Archive& archive, CheckpointTexts* texts = nullptr);

/// Throws CheckpointError unless checkpoint `dir` (with `meta`) was written for `algo` on an env with
/// `spec`'s interface.
void check_matches(const std::string& dir, const CheckpointMeta& meta, const std::string& algo,
                   const envs::EnvSpec& spec);

/// Verifies `dir` and loads its state into `loop`; it must match `algo` and `spec` (check_matches).
/// Throws CheckpointError.
CheckpointMeta load_checkpoint(const std::string& dir, TrainingLoop& loop, const std::string& algo,
                               const envs::EnvSpec& spec, CheckpointTexts* texts = nullptr);

}  // namespace ivrl::agents
