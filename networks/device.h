#pragma once
// Device selection and the torch runtime settings every executable applies.

#include <torch/types.h>

#include <string>

namespace ivrl::networks {

/// The device named by `name` ∈ {cpu, cuda, auto}; auto picks cuda when available. Throws ivrl::Error
/// when cuda is asked for but this LibTorch build or machine has none, or the name is unknown.
torch::Device resolve_device(const std::string& name);

/// The device a rank trains on: for CUDA, GPU `local_rank` modulo the GPUs present (so the ranks of one
/// machine spread over its GPUs instead of all sharing the first); any other device as it is.
torch::Device device_for_rank(torch::Device device, int local_rank);

/// Makes a CUDA `device` this process's current one (so that anything placed on plain "cuda", and NCCL,
/// lands on the rank's own GPU, not GPU 0); nothing for the CPU.
void make_current(torch::Device device);

/// Sets torch's intra-op thread count, and OpenBLAS's when it is the BLAS, to `num_threads` (≥ 1), and
/// flushes denormals to zero.
void configure_torch(int num_threads);

}  // namespace ivrl::networks
