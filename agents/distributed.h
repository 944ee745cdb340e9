#pragma once
// Data-parallel training across processes on PyTorch's own c10d (DESIGN.md: distributed training wraps the
// update step, nothing else knows the world size): where this process stands in the world, read from the
// variables torchrun and Slurm wrappers set, and a process group (a TCPStore rendezvous, ProcessGroupGloo
// collectives) that averages gradients and broadcasts parameters, so that every rank keeps the same
// parameters. The c10d headers stay in distributed.cpp.

#include <ATen/core/Tensor.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/gradient_reducer.h"

namespace ivrl::agents {

/// This process's place in a data-parallel world.
struct WorldPlace {
  int rank = 0;                           ///< RANK: 0 .. world_size − 1; rank 0 hosts the rendezvous
  int world_size = 1;                     ///< WORLD_SIZE: the number of ranks
  int local_rank = 0;                     ///< LOCAL_RANK: index among the ranks of this machine
  int local_world_size = 1;               ///< LOCAL_WORLD_SIZE: ranks on this machine (torchrun sets it)
  std::string master_addr = "127.0.0.1";  ///< MASTER_ADDR: host of rank 0
  int master_port = 29500;                ///< MASTER_PORT: its TCPStore port
};

/// The place described by RANK, WORLD_SIZE, LOCAL_RANK, LOCAL_WORLD_SIZE, MASTER_ADDR and MASTER_PORT as `lookup`
/// (getenv's signature) returns them; none set: a single process. Throws ConfigError naming the variable, its value and
/// what is allowed when one is malformed or they disagree (RANK without WORLD_SIZE, RANK ≥ WORLD_SIZE).
WorldPlace world_place_from(const std::function<const char*(const char*)>& lookup);

/// MASTER_PORT's value as a port (for --nproc, which launches its ranks on it); throws ConfigError naming it.
int master_port_from(const char* value);

/// Which c10d group carries the gradients and parameters (the control traffic always goes through Gloo).
enum class DistBackend {
  kGloo,  ///< ProcessGroupGloo: CPU tensors (CUDA ones are staged through the CPU)
  kNccl,  ///< ProcessGroupNCCL: CUDA tensors, only where LibTorch was built with CUDA and NCCL
};

/// True where this build can make a ProcessGroupNCCL (compiled with USE_C10D_NCCL).
bool nccl_compiled();

/// The backend `--dist-backend NAME` selects for a run on a CUDA device or not: gloo, nccl, or auto (nccl
/// for a CUDA device where compiled, else gloo). Throws ConfigError naming the value and what is allowed, or
/// that this build has no NCCL.
DistBackend choose_backend(const std::string& name, bool cuda_device);

struct ProcessGroupOptions {
  std::chrono::milliseconds timeout{std::chrono::seconds(60)};  ///< the rendezvous and every collective
  std::size_t bucket_bytes = std::size_t{25} << 20;             ///< gradient bytes all-reduced together
  DistBackend backend = DistBackend::kGloo;                     ///< the gradients' and parameters' group
};

/// The ranks of one world, joined. Collectives block until every rank has called them; one that fails (a rank
/// died, or did not call it within the timeout) throws Error with exit code 1, naming this rank.
class ProcessGroup : public GradientReducer {
 public:
  /// Joins the world of `place` through a TCPStore at master_addr:master_port (rank 0 hosts it) and builds
  /// a Gloo group on this host's address. Throws Error (exit 1) naming the rank and the address when not
  /// every rank arrives within the timeout.
  explicit ProcessGroup(const WorldPlace& place, const ProcessGroupOptions& options = {});
  ~ProcessGroup() override;
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const;
  int world_size() const;
  /// Replaces every defined gradient of `params` by its mean over the ranks (float sums in rank order,
  /// bucketed into flat tensors of at most bucket_bytes). Every rank passes the same parameters with the
  /// same gradients defined.
  void average_gradients(const std::vector<at::Tensor>& params) override;
  /// Gives every rank rank `root`'s values of `tensors` (e.g. the initial parameters).
  void broadcast(const std::vector<at::Tensor>& tensors, int root = 0);
  /// Returns once every rank has called it.
  void barrier();

  /// Replaces each of `values` by its sum over the ranks (float64, same length on every rank).
  void sum(std::vector<double>& values);
  /// True on every rank when `flag` is true on any.
  bool any(bool flag);
  /// Gives every rank rank `root`'s `bytes`.
  void broadcast_bytes(std::string& bytes, int root = 0);
  /// At `root`, every rank's `bytes` by rank (root's own entry left empty); elsewhere nothing.
  std::vector<std::string> gather_bytes(const std::string& bytes, int root = 0);
  /// Rank r receives parts[r] of `root`'s parts (one per rank; root keeps its own; ignored elsewhere).
  std::string scatter_bytes(const std::vector<std::string>& parts, int root = 0);

  /// Seconds spent in average_gradients so far (all-reduces, layout checks and copies).
  double gradient_seconds() const;

 private:
  /// Throws Error (exit 1) unless every rank passes as many gradients with as many elements.
  void check_same_layout(const std::vector<at::Tensor>& grads);
  /// Throws std::invalid_argument unless `root` is a rank of this world.
  void check_root(int root) const;
  bool options_backend_is_gloo() const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ivrl::agents
