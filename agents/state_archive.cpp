#include "agents/state_archive.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <cstring>

#include "core/error.h"

namespace ivrl::agents {

namespace {

torch::Tensor read(torch::serialize::InputArchive& archive, const std::string& key) {
  torch::Tensor tensor;
  if (!archive.try_read(key, tensor)) throw CheckpointError(fmt::format("checkpoint has no '{}'", key));
  return tensor;
}

torch::Tensor read_typed(torch::serialize::InputArchive& archive, const std::string& key, torch::ScalarType type) {
  torch::Tensor tensor = read(archive, key);
  if (tensor.scalar_type() != type || tensor.dim() != 1) {
    throw CheckpointError(fmt::format("checkpoint's '{}' has the wrong type", key));
  }
  return tensor.contiguous();
}

}  // namespace

namespace {

void load_checked(torch::nn::Module& module, torch::serialize::InputArchive& archive, const std::string& prefix) {
  torch::NoGradGuard no_grad;
  const auto copy_in = [&](const std::string& key, torch::Tensor& target, bool is_buffer) {
    torch::Tensor stored;
    if (!archive.try_read(key, stored, is_buffer)) {
      throw CheckpointError(fmt::format("the network has no '{}{}' in the checkpoint", prefix, key));
    }
    if (stored.sizes() != target.sizes() || stored.scalar_type() != target.scalar_type()) {
      throw CheckpointError(fmt::format("the network's '{}{}' has shape [{}] in the checkpoint where this run has [{}]",
                                        prefix, key, fmt::join(stored.sizes(), ", "), fmt::join(target.sizes(), ", ")));
    }
    target.copy_(stored);
  };
  for (auto& item : module.named_parameters(/*recurse=*/false)) copy_in(item.key(), item.value(), false);
  for (auto& item : module.named_buffers(/*recurse=*/false)) copy_in(item.key(), item.value(), true);
  for (const auto& child : module.named_children()) {
    torch::serialize::InputArchive child_archive;
    if (!archive.try_read(child.key(), child_archive)) {
      throw CheckpointError(fmt::format("the network has no '{}{}' in the checkpoint", prefix, child.key()));
    }
    load_checked(*child.value(), child_archive, prefix + child.key() + ".");
  }
}

// The optimizer's state map is keyed by the parameter's TensorImpl: as a string in LibTorch 1.x, as the
// pointer itself in 2.x.
template <class Key>
Key state_key(const torch::Tensor& parameter);
template <>
[[maybe_unused]] std::string state_key<std::string>(const torch::Tensor& parameter) {
  return c10::guts::to_string(parameter.unsafeGetTensorImpl());
}
template <>
[[maybe_unused]] void* state_key<void*>(const torch::Tensor& parameter) {
  return parameter.unsafeGetTensorImpl();
}

void check_moment(const torch::Tensor& moment, const torch::Tensor& parameter, std::size_t index, const char* name) {
  if (moment.defined() && moment.sizes() != parameter.sizes()) {
    throw CheckpointError(fmt::format("the optimizer's {} of parameter {} has shape [{}] where the parameter has [{}]",
                                      name, index, fmt::join(moment.sizes(), ", "),
                                      fmt::join(parameter.sizes(), ", ")));
  }
}

}  // namespace

std::string first_line(const std::exception& e) {
  const std::string what = e.what();
  const std::size_t start = what.find_first_not_of("\n ");
  if (start == std::string::npos) return "no message";
  return what.substr(start, what.find('\n', start) - start);
}

void load_module_checked(torch::nn::Module& module, torch::serialize::InputArchive& archive) {
  load_checked(module, archive, "");
}

void check_optimizer_state(const torch::optim::Optimizer& optimizer) {
  using Key = std::decay_t<decltype(optimizer.state().begin()->first)>;
  std::size_t index = 0;
  for (const auto& group : optimizer.param_groups()) {
    for (const torch::Tensor& parameter : group.params()) {
      const auto found = optimizer.state().find(state_key<Key>(parameter));
      if (found != optimizer.state().end()) {
        if (const auto* adam = dynamic_cast<const torch::optim::AdamParamState*>(found->second.get())) {
          check_moment(adam->exp_avg(), parameter, index, "exp_avg");
          check_moment(adam->exp_avg_sq(), parameter, index, "exp_avg_sq");
          check_moment(adam->max_exp_avg_sq(), parameter, index, "max_exp_avg_sq");
        } else if (const auto* rms = dynamic_cast<const torch::optim::RMSpropParamState*>(found->second.get())) {
          check_moment(rms->square_avg(), parameter, index, "square_avg");
          check_moment(rms->momentum_buffer(), parameter, index, "momentum_buffer");
          check_moment(rms->grad_avg(), parameter, index, "grad_avg");
        }
      }
      ++index;
    }
  }
}

void save_module(torch::nn::Module& module, const std::string& path) {
  torch::serialize::OutputArchive archive;
  module.save(archive);
  archive.save_to(path);
}

void load_module(torch::nn::Module& module, const std::string& path, torch::Device device) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path, device);
    load_module_checked(module, archive);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // torch's archive reader throws c10::Error, jit::ErrorReport, ...
    throw CheckpointError(fmt::format("{}: cannot load the model ({}); check the file", path, first_line(e)));
  }
}

void put_int(torch::serialize::OutputArchive& archive, const std::string& key, std::int64_t value) {
  archive.write(key, torch::tensor(std::vector<std::int64_t>{value}, torch::kInt64));
}

void put_doubles(torch::serialize::OutputArchive& archive, const std::string& key, const std::vector<double>& values) {
  archive.write(key, torch::tensor(values, torch::kFloat64).view({static_cast<std::int64_t>(values.size())}));
}

void put_ints(torch::serialize::OutputArchive& archive, const std::string& key, const std::vector<int>& values) {
  archive.write(key, torch::tensor(values, torch::kInt32).view({static_cast<std::int64_t>(values.size())}));
}

void put_rng(torch::serialize::OutputArchive& archive, const std::string& key, const Rng& rng) {
  std::vector<std::int64_t> words(rng.state().size());
  std::memcpy(words.data(), rng.state().data(), sizeof(std::uint64_t) * words.size());
  archive.write(key, torch::tensor(words, torch::kInt64));
}

void put_tensor(torch::serialize::OutputArchive& archive, const std::string& key, const torch::Tensor& tensor) {
  archive.write(key, tensor);
}

std::int64_t get_int(torch::serialize::InputArchive& archive, const std::string& key) {
  const torch::Tensor t = read_typed(archive, key, torch::kInt64);
  if (t.numel() != 1) throw CheckpointError(fmt::format("checkpoint's '{}' is not one integer", key));
  return t.item<std::int64_t>();
}

std::vector<double> get_doubles(torch::serialize::InputArchive& archive, const std::string& key) {
  const torch::Tensor t = read_typed(archive, key, torch::kFloat64);
  return std::vector<double>(t.data_ptr<double>(), t.data_ptr<double>() + t.numel());
}

std::vector<int> get_ints(torch::serialize::InputArchive& archive, const std::string& key) {
  const torch::Tensor t = read_typed(archive, key, torch::kInt32);
  return std::vector<int>(t.data_ptr<int>(), t.data_ptr<int>() + t.numel());
}

void get_rng(torch::serialize::InputArchive& archive, const std::string& key, Rng& rng) {
  const torch::Tensor t = read_typed(archive, key, torch::kInt64);
  Rng::State state{};
  if (t.numel() != static_cast<std::int64_t>(state.size())) {
    throw CheckpointError(fmt::format("checkpoint's '{}' is not an RNG state", key));
  }
  std::memcpy(state.data(), t.data_ptr<std::int64_t>(), sizeof(std::uint64_t) * state.size());
  rng.set_state(state);
}

void get_tensor(torch::serialize::InputArchive& archive, const std::string& key, torch::Tensor& tensor) {
  const torch::Tensor stored = read(archive, key);
  if (stored.sizes() != tensor.sizes() || stored.scalar_type() != tensor.scalar_type()) {
    throw CheckpointError(fmt::format("checkpoint's '{}' has shape {} where this run has {}", key,
                                      fmt::join(stored.sizes(), "x"), fmt::join(tensor.sizes(), "x")));
  }
  torch::NoGradGuard no_grad;
  tensor.copy_(stored);
}

void save_env_states(torch::serialize::OutputArchive& archive, const std::vector<envs::EnvEpisodeState>& states) {
  put_int(archive, "num_envs", static_cast<std::int64_t>(states.size()));
  for (std::size_t i = 0; i < states.size(); ++i) {
    put_int(archive, fmt::format("env/{}/episodes_started", i), states[i].episodes_started);
    put_ints(archive, fmt::format("env/{}/actions", i), states[i].actions);
  }
}

std::vector<envs::EnvEpisodeState> load_env_states(torch::serialize::InputArchive& archive, int num_envs) {
  const std::int64_t stored = get_int(archive, "num_envs");
  if (stored != num_envs) {
    throw CheckpointError(fmt::format("checkpoint holds {} envs where this run has num_envs = {}", stored, num_envs));
  }
  std::vector<envs::EnvEpisodeState> states(static_cast<std::size_t>(num_envs));
  for (std::size_t i = 0; i < states.size(); ++i) {
    states[i].episodes_started = get_int(archive, fmt::format("env/{}/episodes_started", i));
    states[i].actions = get_ints(archive, fmt::format("env/{}/actions", i));
  }
  return states;
}

void save_log_state(torch::serialize::OutputArchive& archive, const TrainingLogState& state) {
  put_doubles(archive, "log/scores", state.scores);
  put_doubles(archive, "log/innate_returns", state.innate_returns);
  put_doubles(archive, "log/tics", state.tics);
  put_int(archive, "log/episodes", state.episodes);
}

TrainingLogState load_log_state(torch::serialize::InputArchive& archive) {
  TrainingLogState state;
  state.scores = get_doubles(archive, "log/scores");
  state.innate_returns = get_doubles(archive, "log/innate_returns");
  state.tics = get_doubles(archive, "log/tics");
  state.episodes = get_int(archive, "log/episodes");
  return state;
}

}  // namespace ivrl::agents
