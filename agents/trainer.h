#pragma once
// A training session on a run directory: what `ivrl-train` does once its flags are resolved. It claims and
// locks the directory, decides between a new run and a resume (same config, the run's own scenario copy,
// checkpoints/latest restored), then drives the algorithm's TrainingLoop while it owns the rest: progress.csv
// and TensorBoard rows, the progress line, checkpoints/latest every checkpoint_interval steps, the periodic
// greedy evaluation that keeps checkpoints/best, stop signals and --stop-at, a diagnostic checkpoint when a
// value becomes non-finite, and at the end model.pt and eval.json.
//
// In a data-parallel world (a ProcessGroup) every rank runs a Trainer on the same command line: rank 0 owns
// the run directory and everything written there; each rank trains its own envs, seeded by rank, from rank 0's
// initial parameters, with gradients averaged over the ranks; every setting counted in agent steps counts
// each rank's own steps, and progress.csv counts all ranks' (its rows are all-ranks statistics). The ranks
// agree on where to stop, checkpoints/latest holds every rank's state, and a resume needs the same world size.

#include <torch/types.h>

#include <cstdint>
#include <memory>
#include <string>

#include "agents/train_config.h"
#include "envs/env_spec.h"

namespace ivrl::agents {

class ProcessGroup;

/// What a session trains, resolved from the command line.
struct TrainSession {
  TrainConfig config;       ///< resolved, env.scenario_text read
  std::string config_yaml;  ///< the resolved config as config.yaml holds it
  envs::EnvSpec spec;       ///< config's env
  torch::Device device = torch::kCPU;
  std::string run_path;           ///< the run directory
  std::int64_t stop_at = 0;       ///< stop this session after that many agent steps (0: at config.steps)
  ProcessGroup* group = nullptr;  ///< the data-parallel world this rank belongs to (not owned); null: alone
};

/// How a session ended.
enum class TrainOutcome {
  kFinished,     ///< config.steps reached: model.pt and eval.json written
  kStopped,      ///< at stop_at: latest written, a rerun goes on
  kInterrupted,  ///< SIGINT/SIGTERM: latest written, a rerun goes on
};

class Trainer {
 public:
  /// Claims session.run_path and prepares the run or its resume, printing the banner (rank 0; the other
  /// ranks take their part from it). Throws Error (a damaged or foreign directory, another config, a
  /// checkpoint that does not fit or was written by another world size; on the other ranks, that rank 0
  /// failed); the directory is then left as it was.
  explicit Trainer(TrainSession session);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  /// Trains to the end of the session. Throws Error (exit 1 with a diagnostic checkpoint for a non-finite
  /// value; IoError for a full disk, latest kept).
  TrainOutcome run();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace ivrl::agents
