#pragma once
// Scalars, vectors and RNG states in torch archives, so a training loop's whole state goes into one
// checkpoint file next to its tensors. Reads throw CheckpointError naming the missing or mistyped key.

#include <torch/nn/module.h>
#include <torch/optim/optimizer.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "agents/training_log.h"
#include "core/rng.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

/// Loads `module`'s parameters and buffers from `archive` (as Module::save wrote them), each of which must be
/// there with this module's shape and dtype; torch's own Module::load would silently take any shape. Throws
/// CheckpointError naming the first tensor that is missing or differs.
void load_module_checked(torch::nn::Module& module, torch::serialize::InputArchive& archive);

/// Throws CheckpointError unless every state tensor of `optimizer` (Adam's or RMSprop's moments) has its
/// parameter's shape: a hostile or foreign checkpoint would otherwise fail inside the next update.
void check_optimizer_state(const torch::optim::Optimizer& optimizer);

/// The first non-empty line of a LibTorch exception's message (they carry a backtrace or a source excerpt).
std::string first_line(const std::exception& e);

/// Writes `module`'s parameters and buffers to `path` (model.pt).
void save_module(torch::nn::Module& module, const std::string& path);
/// Loads what save_module wrote into `module` on `device`. Throws CheckpointError naming the file.
void load_module(torch::nn::Module& module, const std::string& path, torch::Device device);

void put_int(torch::serialize::OutputArchive& archive, const std::string& key, std::int64_t value);
void put_doubles(torch::serialize::OutputArchive& archive, const std::string& key, const std::vector<double>& values);
void put_ints(torch::serialize::OutputArchive& archive, const std::string& key, const std::vector<int>& values);
void put_rng(torch::serialize::OutputArchive& archive, const std::string& key, const Rng& rng);
void put_tensor(torch::serialize::OutputArchive& archive, const std::string& key, const torch::Tensor& tensor);

std::int64_t get_int(torch::serialize::InputArchive& archive, const std::string& key);
std::vector<double> get_doubles(torch::serialize::InputArchive& archive, const std::string& key);
std::vector<int> get_ints(torch::serialize::InputArchive& archive, const std::string& key);
void get_rng(torch::serialize::InputArchive& archive, const std::string& key, Rng& rng);
/// Reads `key` into `tensor` in place (same shape and dtype required).
void get_tensor(torch::serialize::InputArchive& archive, const std::string& key, torch::Tensor& tensor);

/// Every env's episode index and actions so far, under env/<i>/.
void save_env_states(torch::serialize::OutputArchive& archive, const std::vector<envs::EnvEpisodeState>& states);
/// Reads `num_envs` env states; a checkpoint of another number of envs is a CheckpointError.
std::vector<envs::EnvEpisodeState> load_env_states(torch::serialize::InputArchive& archive, int num_envs);
void save_log_state(torch::serialize::OutputArchive& archive, const TrainingLogState& state);
TrainingLogState load_log_state(torch::serialize::InputArchive& archive);

}  // namespace ivrl::agents
