#include "agents/state_archive.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "core/error.h"
#include "core/files.h"
#include "core/memory.h"

namespace ivrl::agents {

namespace {

torch::Tensor read_typed(const Archive& archive, const std::string& key, torch::ScalarType type) {
  const torch::Tensor& tensor = archive.tensor(key);
  if (tensor.scalar_type() != type || tensor.dim() != 1) {
    throw CheckpointError(fmt::format("checkpoint's '{}' has the wrong type", key));
  }
  return tensor;
}

void read_checked(const Archive& archive, torch::nn::Module& module, const std::string& prefix) {
  torch::NoGradGuard no_grad;
  const auto copy_in = [&](const std::string& key, torch::Tensor& target) {
    const torch::Tensor stored = archive.find_tensor(key);
    if (!stored.defined()) {
      throw CheckpointError(fmt::format("the network has no '{}{}' in the checkpoint", prefix, key));
    }
    if (stored.sizes() != target.sizes() || stored.scalar_type() != target.scalar_type()) {
      throw CheckpointError(fmt::format("the network's '{}{}' has shape [{}] in the checkpoint where this run has [{}]",
                                        prefix, key, fmt::join(stored.sizes(), ", "), fmt::join(target.sizes(), ", ")));
    }
    target.copy_(stored);
  };
  std::size_t expected = 0;
  for (auto& item : module.named_parameters(/*recurse=*/false)) copy_in(item.key(), item.value()), ++expected;
  for (auto& item : module.named_buffers(/*recurse=*/false)) copy_in(item.key(), item.value()), ++expected;
  for (const auto& child : module.named_children()) {
    if (!archive.has_child(child.key())) {
      throw CheckpointError(fmt::format("the network has no '{}{}' in the checkpoint", prefix, child.key()));
    }
    read_checked(archive.child(child.key()), *child.value(), prefix + child.key() + ".");
    ++expected;
  }
  if (archive.keys().size() != expected) {
    throw CheckpointError(fmt::format("the network{} in the checkpoint holds {} entries where this run's has {}",
                                      prefix.empty() ? "" : " '" + prefix.substr(0, prefix.size() - 1) + "'",
                                      archive.keys().size(), expected));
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

using StateKey = std::decay_t<decltype(std::declval<torch::optim::Optimizer&>().state().begin()->first)>;

// Optimizer-state kinds in a checkpoint.
constexpr std::int64_t kAdamState = 1;
constexpr std::int64_t kRmspropState = 2;

// Throws CheckpointError unless the stored state `kind` is `wanted` (this run's optimizer).
void check_kind(std::int64_t kind, std::int64_t wanted) {
  if (kind == wanted) return;
  const auto name = [](std::int64_t k) {
    return k == kAdamState ? "Adam" : k == kRmspropState ? "RMSprop" : "unknown";
  };
  throw CheckpointError(
      fmt::format("the checkpoint's optimizer state is {}'s where this run uses {}", name(kind), name(wanted)));
}

void put_moment(Archive& archive, const std::string& key, const torch::Tensor& moment) {
  if (moment.defined()) archive.write(key, moment);
}

// The moment `key` of parameter `index`: present iff `required`, with the parameter's shape and dtype, moved to
// its device.
torch::Tensor get_moment(const Archive& archive, const std::string& key, bool required, const torch::Tensor& parameter,
                         std::size_t index) {
  const torch::Tensor stored = archive.find_tensor(key);
  if (stored.defined() != required) {
    throw CheckpointError(fmt::format("the optimizer's state of parameter {} {} '{}' where this run's optimizer {}",
                                      index, stored.defined() ? "has" : "lacks", key,
                                      required ? "needs it" : "has none"));
  }
  if (!required) return {};
  if (stored.sizes() != parameter.sizes() || stored.scalar_type() != parameter.scalar_type()) {
    throw CheckpointError(fmt::format("the optimizer's {} of parameter {} has shape [{}] where the parameter has [{}]",
                                      key, index, fmt::join(stored.sizes(), ", "), fmt::join(parameter.sizes(), ", ")));
  }
  return stored.to(parameter.device());
}

void write_param_state(Archive& archive, const torch::optim::OptimizerParamState& state) {
  if (const auto* adam = dynamic_cast<const torch::optim::AdamParamState*>(&state)) {
    put_int(archive, "kind", kAdamState);
    put_int(archive, "step", adam->step());
    put_moment(archive, "exp_avg", adam->exp_avg());
    put_moment(archive, "exp_avg_sq", adam->exp_avg_sq());
    put_moment(archive, "max_exp_avg_sq", adam->max_exp_avg_sq());
  } else if (const auto* rms = dynamic_cast<const torch::optim::RMSpropParamState*>(&state)) {
    put_int(archive, "kind", kRmspropState);
    put_int(archive, "step", rms->step());
    put_moment(archive, "square_avg", rms->square_avg());
    put_moment(archive, "momentum_buffer", rms->momentum_buffer());
    put_moment(archive, "grad_avg", rms->grad_avg());
  } else {
    throw CheckpointError("the optimizer's state cannot be saved (only Adam and RMSprop are; internal error)");
  }
}

std::unique_ptr<torch::optim::OptimizerParamState> read_param_state(const Archive& archive,
                                                                    const torch::optim::OptimizerOptions& options,
                                                                    const torch::Tensor& parameter, std::size_t index) {
  const std::int64_t kind = get_int(archive, "kind");
  const std::int64_t step = get_int(archive, "step");
  if (step < 0) throw CheckpointError(fmt::format("the optimizer's step of parameter {} is negative", index));
  if (const auto* adam = dynamic_cast<const torch::optim::AdamOptions*>(&options)) {
    check_kind(kind, kAdamState);
    auto state = std::make_unique<torch::optim::AdamParamState>();
    state->step(step);
    state->exp_avg(get_moment(archive, "exp_avg", true, parameter, index));
    state->exp_avg_sq(get_moment(archive, "exp_avg_sq", true, parameter, index));
    state->max_exp_avg_sq(get_moment(archive, "max_exp_avg_sq", adam->amsgrad(), parameter, index));
    return state;
  }
  if (const auto* rms = dynamic_cast<const torch::optim::RMSpropOptions*>(&options)) {
    check_kind(kind, kRmspropState);
    auto state = std::make_unique<torch::optim::RMSpropParamState>();
    state->step(step);
    state->square_avg(get_moment(archive, "square_avg", true, parameter, index));
    state->momentum_buffer(get_moment(archive, "momentum_buffer", rms->momentum() > 0, parameter, index));
    state->grad_avg(get_moment(archive, "grad_avg", rms->centered(), parameter, index));
    return state;
  }
  throw CheckpointError("this run's optimizer cannot be restored (only Adam and RMSprop are; internal error)");
}

}  // namespace

std::string first_line(const std::exception& e) {
  const std::string what = e.what();
  const std::size_t start = what.find_first_not_of("\n ");
  if (start == std::string::npos) return "no message";
  return what.substr(start, what.find('\n', start) - start);
}

void write_module(Archive& archive, torch::nn::Module& module) {
  for (const auto& item : module.named_parameters(/*recurse=*/false)) archive.write(item.key(), item.value());
  for (const auto& item : module.named_buffers(/*recurse=*/false)) archive.write(item.key(), item.value());
  for (const auto& child : module.named_children()) write_module(archive.add_child(child.key()), *child.value());
}

void read_module(const Archive& archive, torch::nn::Module& module) {
  read_checked(archive, module, "");
}

void write_optimizer(Archive& archive, const torch::optim::Optimizer& optimizer) {
  std::vector<double> lrs;
  std::size_t index = 0;
  for (const auto& group : optimizer.param_groups()) {
    lrs.push_back(group.options().get_lr());
    for (const torch::Tensor& parameter : group.params()) {
      const auto found = optimizer.state().find(state_key<StateKey>(parameter));
      if (found != optimizer.state().end()) {
        write_param_state(archive.add_child(fmt::format("param{}", index)), *found->second);
      }
      ++index;
    }
  }
  put_doubles(archive, "lr", lrs);
}

void read_optimizer(const Archive& archive, torch::optim::Optimizer& optimizer) {
  const std::vector<double> lrs = get_doubles(archive, "lr");
  if (lrs.size() != optimizer.param_groups().size()) {
    throw CheckpointError(fmt::format("the checkpoint's optimizer has {} parameter groups where this run's has {}",
                                      lrs.size(), optimizer.param_groups().size()));
  }
  std::decay_t<decltype(optimizer.state())> restored;
  std::size_t index = 0;
  std::size_t entries = 1;  // "lr"
  for (std::size_t g = 0; g < lrs.size(); ++g) {
    const auto& group = optimizer.param_groups()[g];
    if (!std::isfinite(lrs[g]) || lrs[g] < 0) {
      throw CheckpointError(fmt::format("the checkpoint's optimizer has lr {} in group {}", lrs[g], g));
    }
    for (const torch::Tensor& parameter : group.params()) {
      const std::string key = fmt::format("param{}", index);
      if (archive.has_child(key)) {
        restored[state_key<StateKey>(parameter)] =
            read_param_state(archive.child(key), group.options(), parameter, index);
        ++entries;
      }
      ++index;
    }
  }
  if (archive.keys().size() != entries) {
    throw CheckpointError(
        fmt::format("the checkpoint's optimizer holds state for parameters this run does not have "
                    "({} entries where {} fit)",
                    archive.keys().size(), entries));
  }
  // All checked: only now is the optimizer changed.
  optimizer.state() = std::move(restored);
  for (std::size_t g = 0; g < lrs.size(); ++g) optimizer.param_groups()[g].options().set_lr(lrs[g]);
}

void save_module(torch::nn::Module& module, const std::string& path) {
  Archive archive;
  write_module(archive, module);
  write_file_atomic(path, archive.to_bytes());
}

void load_module(torch::nn::Module& module, const std::string& path) {
  try {
    read_module(Archive::from_bytes(read_file(path, available_memory_bytes())), module);
  } catch (const Error& e) {
    throw CheckpointError(fmt::format("{}: cannot load the model: {}", path, e.what()));
  }
}

void put_int(Archive& archive, const std::string& key, std::int64_t value) {
  archive.write(key, torch::tensor(std::vector<std::int64_t>{value}, torch::kInt64));
}

void put_doubles(Archive& archive, const std::string& key, const std::vector<double>& values) {
  archive.write(key, torch::tensor(values, torch::kFloat64).view({static_cast<std::int64_t>(values.size())}));
}

void put_ints(Archive& archive, const std::string& key, const std::vector<int>& values) {
  archive.write(key, torch::tensor(values, torch::kInt32).view({static_cast<std::int64_t>(values.size())}));
}

void put_rng(Archive& archive, const std::string& key, const Rng& rng) {
  std::vector<std::int64_t> words(rng.state().size());
  std::memcpy(words.data(), rng.state().data(), sizeof(std::uint64_t) * words.size());
  archive.write(key, torch::tensor(words, torch::kInt64));
}

void put_tensor(Archive& archive, const std::string& key, const torch::Tensor& tensor) {
  archive.write(key, tensor);
}

std::int64_t get_int(const Archive& archive, const std::string& key) {
  const torch::Tensor t = read_typed(archive, key, torch::kInt64);
  if (t.numel() != 1) throw CheckpointError(fmt::format("checkpoint's '{}' is not one integer", key));
  return t.item<std::int64_t>();
}

std::vector<double> get_doubles(const Archive& archive, const std::string& key) {
  const torch::Tensor t = read_typed(archive, key, torch::kFloat64);
  return std::vector<double>(t.data_ptr<double>(), t.data_ptr<double>() + t.numel());
}

std::vector<int> get_ints(const Archive& archive, const std::string& key) {
  const torch::Tensor t = read_typed(archive, key, torch::kInt32);
  return std::vector<int>(t.data_ptr<int>(), t.data_ptr<int>() + t.numel());
}

void get_rng(const Archive& archive, const std::string& key, Rng& rng) {
  const torch::Tensor t = read_typed(archive, key, torch::kInt64);
  Rng::State state{};
  if (t.numel() != static_cast<std::int64_t>(state.size())) {
    throw CheckpointError(fmt::format("checkpoint's '{}' is not an RNG state", key));
  }
  std::memcpy(state.data(), t.data_ptr<std::int64_t>(), sizeof(std::uint64_t) * state.size());
  if (state == Rng::State{}) {  // xoshiro256** never leaves the all-zero state: it would draw 0 forever
    throw CheckpointError(fmt::format("checkpoint's '{}' is an all-zero RNG state, which no run writes", key));
  }
  rng.set_state(state);
}

void get_tensor(const Archive& archive, const std::string& key, torch::Tensor& tensor) {
  const torch::Tensor& stored = archive.tensor(key);
  if (stored.sizes() != tensor.sizes() || stored.scalar_type() != tensor.scalar_type()) {
    throw CheckpointError(fmt::format("checkpoint's '{}' has shape {} where this run has {}", key,
                                      fmt::join(stored.sizes(), "x"), fmt::join(tensor.sizes(), "x")));
  }
  torch::NoGradGuard no_grad;
  tensor.copy_(stored);
}

void save_env_states(Archive& archive, const std::vector<envs::EnvEpisodeState>& states) {
  put_int(archive, "num_envs", static_cast<std::int64_t>(states.size()));
  for (std::size_t i = 0; i < states.size(); ++i) {
    put_int(archive, fmt::format("env/{}/episodes_started", i), states[i].episodes_started);
    put_ints(archive, fmt::format("env/{}/actions", i), states[i].actions);
  }
}

std::vector<envs::EnvEpisodeState> load_env_states(const Archive& archive, int num_envs) {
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

void save_log_state(Archive& archive, const TrainingLogState& state) {
  put_doubles(archive, "log/scores", state.scores);
  put_doubles(archive, "log/innate_returns", state.innate_returns);
  put_doubles(archive, "log/tics", state.tics);
  put_int(archive, "log/episodes", state.episodes);
}

TrainingLogState load_log_state(const Archive& archive) {
  TrainingLogState state;
  state.scores = get_doubles(archive, "log/scores");
  state.innate_returns = get_doubles(archive, "log/innate_returns");
  state.tics = get_doubles(archive, "log/tics");
  state.episodes = get_int(archive, "log/episodes");
  return state;
}

}  // namespace ivrl::agents
