#pragma once
// Networks, optimizers, scalars, vectors and RNG states in Archives (agents/archive.h), so a training loop's
// whole state goes into one checkpoint file. Reads throw CheckpointError naming the missing or mistyped key.

#include <torch/nn/module.h>
#include <torch/optim/optimizer.h>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "agents/archive.h"
#include "agents/training_log.h"
#include "core/rng.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

/// Writes `module`'s parameters and buffers (its own as tensors, each child's as a nested archive).
void write_module(Archive& archive, torch::nn::Module& module);
/// Loads what write_module wrote into `module`: each parameter and buffer must be there with this module's
/// shape and dtype. Throws CheckpointError naming the first tensor that is missing or differs.
void read_module(const Archive& archive, torch::nn::Module& module);

/// Writes `optimizer`'s per-parameter state (Adam's or RMSprop's step and moments) and each group's lr.
void write_optimizer(Archive& archive, const torch::optim::Optimizer& optimizer);
/// Restores what write_optimizer wrote into an optimizer of the same kind over parameters of the same shapes
/// (moments moved to each parameter's device). Throws CheckpointError naming what is missing or differs.
void read_optimizer(const Archive& archive, torch::optim::Optimizer& optimizer);

/// The first non-empty line of a LibTorch exception's message (they carry a backtrace or a source excerpt).
std::string first_line(const std::exception& e);

/// Writes `module`'s parameters and buffers to `path` (model.pt) as one Archive, atomically.
void save_module(torch::nn::Module& module, const std::string& path);
/// Loads what save_module wrote into `module` (read_module's checks). Throws CheckpointError naming the file.
void load_module(torch::nn::Module& module, const std::string& path);

void put_int(Archive& archive, const std::string& key, std::int64_t value);
void put_doubles(Archive& archive, const std::string& key, const std::vector<double>& values);
void put_ints(Archive& archive, const std::string& key, const std::vector<int>& values);
void put_rng(Archive& archive, const std::string& key, const Rng& rng);
void put_tensor(Archive& archive, const std::string& key, const torch::Tensor& tensor);

std::int64_t get_int(const Archive& archive, const std::string& key);
std::vector<double> get_doubles(const Archive& archive, const std::string& key);
std::vector<int> get_ints(const Archive& archive, const std::string& key);
void get_rng(const Archive& archive, const std::string& key, Rng& rng);
/// Reads `key` into `tensor` in place (same shape and dtype required).
void get_tensor(const Archive& archive, const std::string& key, torch::Tensor& tensor);

/// Every env's episode index and actions so far, under env/<i>/.
void save_env_states(Archive& archive, const std::vector<envs::EnvEpisodeState>& states);
/// Reads `num_envs` env states; a checkpoint of another number of envs is a CheckpointError.
std::vector<envs::EnvEpisodeState> load_env_states(const Archive& archive, int num_envs);
void save_log_state(Archive& archive, const TrainingLogState& state);
TrainingLogState load_log_state(const Archive& archive);

}  // namespace ivrl::agents
