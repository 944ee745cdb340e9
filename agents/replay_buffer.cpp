#include "agents/replay_buffer.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "agents/state_archive.h"
#include "core/error.h"

namespace ivrl::agents {

ReplayBuffer::ReplayBuffer(ReplayBufferOptions options) : options_(std::move(options)) {
  if (options_.num_envs < 1 || options_.capacity < options_.num_envs * 4) {
    throw std::invalid_argument("ReplayBuffer: capacity must be at least 4 slots per env");
  }
  if (options_.stack < 1 || options_.frame_shape.empty()) throw std::invalid_argument("ReplayBuffer: bad frame shape");
  if (options_.num_actions < 1) throw std::invalid_argument("ReplayBuffer: num_actions must be positive");
  ring_ = options_.capacity / options_.num_envs;
  frame_elements_ = 1;
  for (const std::int64_t d : options_.frame_shape) frame_elements_ *= d;
  const std::int64_t slots = ring_ * options_.num_envs;
  std::vector<std::int64_t> shape = {slots};
  shape.insert(shape.end(), options_.frame_shape.begin(), options_.frame_shape.end());
  frames_ = torch::zeros(
      shape, torch::TensorOptions().dtype(options_.pixels ? torch::kUInt8 : torch::kFloat32).device(options_.device));
  actions_ = torch::zeros({slots}, torch::kInt32);
  rewards_ = torch::zeros({slots}, torch::kFloat32);
  flags_.assign(static_cast<std::size_t>(slots), 0);
  head_.assign(static_cast<std::size_t>(options_.num_envs), -1);
  written_.assign(static_cast<std::size_t>(options_.num_envs), 0);
}

std::int64_t ReplayBuffer::bytes_per_slot() const {
  const std::int64_t frame = frame_elements_ * (options_.pixels ? 1 : 4);
  return frame + 4 /*action*/ + 4 /*reward*/ + 1 /*flags*/;
}

void ReplayBuffer::write_frame(int env, std::int64_t t, const torch::Tensor& obs, int frame) {
  // Frame j is channels (pixels) or elements (vectors) j·frame_shape[0] onwards; frame −1 is the newest.
  const std::int64_t size = options_.frame_shape[0];
  const std::int64_t from = frame < 0 ? obs.size(0) - size : frame * size;
  frames_[slot(env, t)].copy_(obs.narrow(0, from, size));
  flags_[static_cast<std::size_t>(slot(env, t))] = 0;
  head_[static_cast<std::size_t>(env)] = t;
  ++written_[static_cast<std::size_t>(env)];
}

void ReplayBuffer::start_episode(int env, const torch::Tensor& obs) {
  const std::int64_t t = head_[static_cast<std::size_t>(env)] + 1;
  write_frame(env, t, obs);
  flags_[static_cast<std::size_t>(slot(env, t))] = kEpisodeStart;
}

void ReplayBuffer::resume_episode(int env, const torch::Tensor& obs) {
  const std::int64_t first = head_[static_cast<std::size_t>(env)] + 1;
  for (int j = 0; j < options_.stack; ++j) write_frame(env, first + j, obs, j);
  flags_[static_cast<std::size_t>(slot(env, first))] = kEpisodeStart;  // no transitions: stacks only
}

void ReplayBuffer::add(int env, std::int64_t action, float reward, bool terminated, bool truncated,
                       const torch::Tensor& next_or_final_obs) {
  const std::int64_t t = head_[static_cast<std::size_t>(env)];
  if (t < 0) throw std::logic_error("ReplayBuffer::add before start_episode for env " + std::to_string(env));
  const std::int64_t s = slot(env, t);
  actions_[s] = static_cast<std::int32_t>(action);
  rewards_[s] = reward;
  auto& flags = flags_[static_cast<std::size_t>(s)];
  flags |= kTransition;
  if (terminated) flags |= kTerminated;
  if (truncated) flags |= kTruncated;
  write_frame(env, t + 1, next_or_final_obs);
}

bool ReplayBuffer::sampleable(int env, std::int64_t t, int n_step) const {
  const std::int64_t head = head_[static_cast<std::size_t>(env)];
  const std::int64_t oldest = head - ring_ + 1;
  if (t < oldest || t >= head) return false;
  // The n-step window: stop after an episode end; otherwise all n transitions must exist.
  for (int i = 0; i < n_step; ++i) {
    const std::int64_t u = t + i;
    if (u >= head) return false;
    const std::uint8_t f = flags_[static_cast<std::size_t>(slot(env, u))];
    if ((f & kTransition) == 0) return false;
    if ((f & (kTerminated | kTruncated)) != 0) break;
  }
  // The observation's stack reaches back to its episode start or stack − 1 frames, whichever is nearer.
  std::int64_t cur = t;
  for (int j = 1; j < options_.stack; ++j) {
    if ((flags_[static_cast<std::size_t>(slot(env, cur))] & kEpisodeStart) != 0) break;
    --cur;
    if (cur < oldest) return false;
  }
  return true;
}

void ReplayBuffer::stack_indices(int env, std::int64_t t, std::int64_t* out) const {
  std::int64_t cur = t;
  out[options_.stack - 1] = slot(env, cur);
  for (int j = options_.stack - 2; j >= 0; --j) {
    if ((flags_[static_cast<std::size_t>(slot(env, cur))] & kEpisodeStart) == 0) --cur;
    out[j] = slot(env, cur);
  }
}

std::int64_t ReplayBuffer::size() const {
  std::int64_t count = 0;
  for (int env = 0; env < options_.num_envs; ++env) {
    const std::int64_t head = head_[static_cast<std::size_t>(env)];
    for (std::int64_t t = std::max<std::int64_t>(0, head - ring_ + 1); t < head; ++t) count += sampleable(env, t, 1);
  }
  return count;
}

ReplayBatch ReplayBuffer::sample(std::int64_t batch, int n_step, double gamma, Rng& rng) const {
  if (batch < 1 || n_step < 1) throw std::invalid_argument("ReplayBuffer::sample: batch and n_step must be positive");
  const auto stack = static_cast<std::int64_t>(options_.stack);
  torch::Tensor obs_index = torch::empty({batch * stack}, torch::kInt64);
  torch::Tensor next_index = torch::empty({batch * stack}, torch::kInt64);
  torch::Tensor first_index = torch::empty({batch}, torch::kInt64);
  torch::Tensor returns = torch::zeros({batch}, torch::kFloat32);
  torch::Tensor discount = torch::empty({batch}, torch::kFloat32);
  auto obs_i = obs_index.accessor<std::int64_t, 1>();
  auto next_i = next_index.accessor<std::int64_t, 1>();
  auto first_i = first_index.accessor<std::int64_t, 1>();
  auto ret = returns.accessor<float, 1>();
  auto disc = discount.accessor<float, 1>();
  const auto rewards = rewards_.accessor<float, 1>();

  std::int64_t filled = 0;
  for (std::int64_t attempt = 0; filled < batch; ++attempt) {
    if (attempt > 1000 * batch + 10000) {
      throw Error(fmt::format("the replay buffer holds {} transitions that can be sampled with {}-step returns, too "
                              "few to fill a batch of {} (a damaged checkpoint, or dqn.learning_starts too early)",
                              size(), n_step, batch),
                  kExitFailure);
    }
    const int env = static_cast<int>(rng.below(static_cast<std::uint32_t>(options_.num_envs)));
    const std::int64_t head = head_[static_cast<std::size_t>(env)];
    const std::int64_t span = std::min<std::int64_t>(ring_, head + 1);
    if (span < 2) continue;
    const std::int64_t t = head - static_cast<std::int64_t>(rng.below(static_cast<std::uint32_t>(span)));
    if (!sampleable(env, t, n_step)) continue;
    double factor = 1.0;
    int steps = 0;
    bool terminated = false;
    for (int i = 0; i < n_step; ++i) {
      const std::int64_t s = slot(env, t + i);
      ret[filled] += static_cast<float>(factor * rewards[s]);
      factor *= gamma;
      ++steps;
      const std::uint8_t f = flags_[static_cast<std::size_t>(s)];
      terminated = (f & kTerminated) != 0;
      if ((f & (kTerminated | kTruncated)) != 0) break;
    }
    disc[filled] = terminated ? 0.F : static_cast<float>(factor);
    first_i[filled] = slot(env, t);
    stack_indices(env, t, &obs_i[filled * stack]);
    stack_indices(env, t + steps, &next_i[filled * stack]);
    ++filled;
  }
  auto gather = [&](const torch::Tensor& index) {
    torch::Tensor frames = frames_.index_select(0, index.to(options_.device));
    std::vector<std::int64_t> shape = {batch, stack * options_.frame_shape[0]};
    shape.insert(shape.end(), options_.frame_shape.begin() + 1, options_.frame_shape.end());
    return frames.reshape(shape);
  };
  ReplayBatch out;
  out.obs = gather(obs_index);
  out.next_obs = gather(next_index);
  out.actions = actions_.index_select(0, first_index).to(torch::kInt64).to(options_.device);
  out.returns = returns.to(options_.device);
  out.discount = discount.to(options_.device);
  return out;
}

namespace {

torch::Tensor host_tensor(const std::vector<std::int64_t>& values) {
  return torch::tensor(values, torch::kInt64).view({static_cast<std::int64_t>(values.size())});
}

}  // namespace

ReplayBatch ReplayBatch::to(torch::Device device) const {
  const auto move = [&](const torch::Tensor& t) { return t.defined() ? t.to(device) : t; };
  return ReplayBatch{move(obs), move(actions), move(returns), move(next_obs), move(discount)};
}

std::int64_t ReplayBuffer::filled(int env) const {
  return std::min(written_[static_cast<std::size_t>(env)], ring_);
}

void ReplayBuffer::save(Archive& archive) const {
  // Only the written slots: each env's ring fills from its slot 0, so they are its first filled(env) slots.
  put_tensor(archive, "head", host_tensor(head_));
  put_tensor(archive, "written", host_tensor(written_));
  const torch::Tensor flags = torch::from_blob(const_cast<std::uint8_t*>(flags_.data()),
                                               {static_cast<std::int64_t>(flags_.size())}, torch::kUInt8);
  for (int env = 0; env < options_.num_envs; ++env) {
    const std::int64_t begin = env * ring_;
    const std::int64_t n = filled(env);
    const std::string prefix = fmt::format("env{}/", env);
    put_tensor(archive, prefix + "frames", frames_.narrow(0, begin, n));  // the archive keeps a copy
    put_tensor(archive, prefix + "actions", actions_.narrow(0, begin, n));
    put_tensor(archive, prefix + "rewards", rewards_.narrow(0, begin, n));
    put_tensor(archive, prefix + "flags", flags.narrow(0, begin, n));
  }
}

namespace {

// Positions beyond this are refused on load: t + 1 and the write count must never overflow.
constexpr std::int64_t kMaxWritten = std::int64_t{1} << 62U;

}  // namespace

void ReplayBuffer::load(const Archive& archive) {
  torch::Tensor head = host_tensor(head_);
  get_tensor(archive, "head", head);
  torch::Tensor written = host_tensor(written_);
  get_tensor(archive, "written", written);
  std::vector<std::int64_t> heads(head_.size());
  std::vector<std::int64_t> writes(written_.size());
  for (std::size_t i = 0; i < head_.size(); ++i) {
    heads[i] = head[static_cast<std::int64_t>(i)].item<std::int64_t>();
    writes[i] = written[static_cast<std::int64_t>(i)].item<std::int64_t>();
    // Every env has started an episode (its first frame written) before any checkpoint: at least 1.
    if (writes[i] < 1 || writes[i] > kMaxWritten || heads[i] != writes[i] - 1) {
      throw CheckpointError(
          fmt::format("the replay buffer's env {} has {} frames written and its last at {}; the "
                      "checkpoint is inconsistent",
                      i, writes[i], heads[i]));
    }
  }
  // The transition fields first (9 bytes a slot), checked before anything is kept; then the frames, read in
  // place (no second copy of the largest part of a checkpoint).
  struct Fields {
    torch::Tensor actions, rewards, flags;
  };
  std::vector<Fields> rings;
  for (int env = 0; env < options_.num_envs; ++env) {
    const std::int64_t n = std::min(writes[static_cast<std::size_t>(env)], ring_);
    const std::string prefix = fmt::format("env{}/", env);
    Fields fields{torch::empty({n}, torch::kInt32), torch::empty({n}, torch::kFloat32),
                  torch::empty({n}, torch::kUInt8)};
    get_tensor(archive, prefix + "actions", fields.actions);
    get_tensor(archive, prefix + "rewards", fields.rewards);
    get_tensor(archive, prefix + "flags", fields.flags);
    check_fields(env, fields.actions, fields.rewards, fields.flags);
    rings.push_back(std::move(fields));
  }
  for (int env = 0; env < options_.num_envs; ++env) {
    const Fields& fields = rings[static_cast<std::size_t>(env)];
    const std::int64_t begin = env * ring_;
    const std::int64_t n = fields.flags.size(0);
    torch::Tensor frames = frames_.narrow(0, begin, n);
    get_tensor(archive, fmt::format("env{}/frames", env), frames);
    actions_.narrow(0, begin, n).copy_(fields.actions);
    rewards_.narrow(0, begin, n).copy_(fields.rewards);
    std::memcpy(flags_.data() + begin, fields.flags.data_ptr<std::uint8_t>(), static_cast<std::size_t>(n));
  }
  written_ = writes;
  head_ = heads;
}

void ReplayBuffer::check_fields(int env, const torch::Tensor& actions, const torch::Tensor& rewards,
                                const torch::Tensor& flags) const {
  if (actions.numel() == 0) return;
  const std::int64_t lowest = actions.min().item<std::int64_t>();
  const std::int64_t highest = actions.max().item<std::int64_t>();
  if (lowest < 0 || highest >= options_.num_actions) {
    throw CheckpointError(fmt::format("the replay buffer's env {} holds action {} where this run has actions 0 to {}",
                                      env, lowest < 0 ? lowest : highest, options_.num_actions - 1));
  }
  if (!torch::isfinite(rewards).all().item<bool>()) {
    throw CheckpointError(fmt::format("the replay buffer's env {} holds a reward that is not finite", env));
  }
  constexpr int kKnownFlags = kTransition | kTerminated | kTruncated | kEpisodeStart;
  if (flags.bitwise_and(~kKnownFlags & 0xFF).any().item<bool>()) {
    throw CheckpointError(fmt::format("the replay buffer's env {} holds flags that no run writes", env));
  }
}

}  // namespace ivrl::agents
