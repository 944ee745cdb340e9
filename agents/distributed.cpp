#include "agents/distributed.h"

#include <fmt/format.h>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/text.h"

namespace ivrl::agents {

namespace {

constexpr int kMaxWorldSize = 4096;
constexpr std::size_t kMaxAddressLength = 255;

// `value` of variable `name` as an integer in [min, max]; throws ConfigError naming both otherwise.
int parse_variable(const char* name, const char* value, int min, int max) {
  const bool digits_only =
      *value != '\0' && std::all_of(value, value + std::strlen(value), [](char c) { return c >= '0' && c <= '9'; });
  errno = 0;
  char* end = nullptr;
  const long parsed = std::strtol(value, &end, 10);
  if (!digits_only || *end != '\0' || errno != 0 || parsed < min || parsed > max) {
    throw ConfigError(fmt::format("environment variable {}='{}' is not an integer in [{}, {}]; set it as torchrun does",
                                  name, printable(value), min, max));
  }
  return static_cast<int>(parsed);
}

bool is_host_character(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' ||
         c == ':' || c == '_';
}

// The first line of a c10d error, which otherwise carries a C++ backtrace.
std::string first_line(const std::exception& e) {
  const std::string what = e.what();
  return what.substr(0, what.find('\n'));
}

}  // namespace

WorldPlace world_place_from(const std::function<const char*(const char*)>& lookup) {
  WorldPlace place;
  const char* rank = lookup("RANK");
  const char* world = lookup("WORLD_SIZE");
  if (world == nullptr) {
    if (rank != nullptr)
      throw ConfigError("environment variable RANK is set but WORLD_SIZE is not; set both, or neither");
    return place;
  }
  place.world_size = parse_variable("WORLD_SIZE", world, 1, kMaxWorldSize);
  if (rank == nullptr && place.world_size > 1) {
    throw ConfigError(fmt::format("WORLD_SIZE={} but RANK is not set; give every process its RANK", place.world_size));
  }
  place.rank = rank == nullptr ? 0 : parse_variable("RANK", rank, 0, place.world_size - 1);
  if (const char* local = lookup("LOCAL_RANK"))
    place.local_rank = parse_variable("LOCAL_RANK", local, 0, kMaxWorldSize - 1);
  if (const char* port = lookup("MASTER_PORT")) place.master_port = parse_variable("MASTER_PORT", port, 1, 65535);
  if (const char* address = lookup("MASTER_ADDR")) {
    const std::string text = address;
    if (text.empty() || text.size() > kMaxAddressLength || !std::all_of(text.begin(), text.end(), is_host_character)) {
      throw ConfigError(
          fmt::format("environment variable MASTER_ADDR='{}' is not a host name or address; set rank "
                      "0's host, e.g. MASTER_ADDR=10.0.0.1",
                      printable(text)));
    }
    place.master_addr = text;
  }
  return place;
}

struct ProcessGroup::Impl {
  WorldPlace place;
  ProcessGroupOptions options;
  c10::intrusive_ptr<c10d::TCPStore> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;

  // Issues a collective with `issue` and waits for it; a failure, when issued or while waiting, becomes one
  // line naming this rank and what it was doing.
  template <class Issue>
  void run(Issue&& issue, const char* what) const {
    try {
      issue()->wait(options.timeout);
    } catch (const std::exception& e) {
      throw Error(fmt::format("rank {} of {}: the {} failed (another rank died or did not join within {} s): {}",
                              place.rank, place.world_size, what, options.timeout.count() / 1000.0, first_line(e)),
                  kExitFailure);
    }
  }
};

ProcessGroup::ProcessGroup(const WorldPlace& place, const ProcessGroupOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->place = place;
  impl_->options = options;
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<std::uint16_t>(place.master_port);
    store_options.isServer = place.rank == 0;
    store_options.numWorkers = static_cast<std::size_t>(place.world_size);
    store_options.waitWorkers = true;
    store_options.timeout = options.timeout;
    impl_->store = c10::make_intrusive<c10d::TCPStore>(place.master_addr, store_options);
    auto gloo = c10d::ProcessGroupGloo::Options::create(options.timeout);
    // As torch.distributed: the interface GLOO_SOCKET_IFNAME names, else the address this host's name resolves to.
    const char* interface = std::getenv("GLOO_SOCKET_IFNAME");
    gloo->devices.push_back(interface != nullptr && *interface != '\0'
                                ? c10d::ProcessGroupGloo::createDeviceForInterface(interface)
                                : c10d::ProcessGroupGloo::createDefaultDevice());
    gloo->threads = 1;  // one collective at a time; the learners' own threads do the compute
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, place.rank, place.world_size, gloo);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(fmt::format("rank {} of {}: the rendezvous at {}:{} did not complete within {} s (is rank 0 running, "
                            "and are MASTER_ADDR and MASTER_PORT the same on every rank?): {}",
                            place.rank, place.world_size, place.master_addr, place.master_port,
                            options.timeout.count() / 1000.0, first_line(e)),
                kExitFailure);
  }
}

ProcessGroup::~ProcessGroup() = default;

int ProcessGroup::rank() const {
  return impl_->place.rank;
}

int ProcessGroup::world_size() const {
  return impl_->place.world_size;
}

void ProcessGroup::check_same_layout(const std::vector<at::Tensor>& grads) {
  // Every rank's (count, elements) and their squares summed: all equal iff sum = n·x and sum of squares =
  // n·x² (one tiny all-reduce instead of a hang or mixed-up buckets when a rank's gradients differ).
  const auto count = static_cast<std::int64_t>(grads.size());
  std::int64_t elements = 0;
  for (const at::Tensor& g : grads) elements += g.numel();
  std::vector<at::Tensor> sums = {torch::tensor({count, elements, count * count, elements * elements}, torch::kInt64)};
  impl_->run([&] { return impl_->group->allreduce(sums); }, "gradient layout check");
  const std::int64_t n = impl_->place.world_size;
  const auto s = sums[0].accessor<std::int64_t, 1>();
  if (s[0] != n * count || s[1] != n * elements || s[2] != n * count * count || s[3] != n * elements * elements) {
    throw Error(fmt::format("rank {} of {}: the ranks' gradients differ ({} defined, {} elements here): every rank "
                            "must run the same algorithm on the same network",
                            impl_->place.rank, impl_->place.world_size, count, elements),
                kExitFailure);
  }
}

void ProcessGroup::average_gradients(const std::vector<at::Tensor>& params) {
  torch::NoGradGuard no_grad;
  std::vector<at::Tensor> grads;
  for (const at::Tensor& p : params) {
    if (p.grad().defined()) grads.push_back(p.grad());
  }
  check_same_layout(grads);
  const double scale = 1.0 / impl_->place.world_size;
  std::size_t begin = 0;
  while (begin < grads.size()) {
    // One bucket: consecutive gradients of one dtype up to bucket_bytes (at least one).
    std::size_t end = begin;
    std::size_t bytes = 0;
    while (end < grads.size() && grads[end].scalar_type() == grads[begin].scalar_type() &&
           (end == begin || bytes + grads[end].nbytes() <= impl_->options.bucket_bytes)) {
      bytes += grads[end].nbytes();
      ++end;
    }
    std::vector<at::Tensor> flat_parts;
    for (std::size_t i = begin; i < end; ++i) flat_parts.push_back(grads[i].reshape({-1}));
    std::vector<at::Tensor> bucket = {torch::cat(flat_parts)};
    impl_->run([&] { return impl_->group->allreduce(bucket); }, "gradient all-reduce");
    bucket[0].mul_(scale);
    std::int64_t offset = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const std::int64_t n = grads[i].numel();
      grads[i].copy_(bucket[0].narrow(0, offset, n).view_as(grads[i]));
      offset += n;
    }
    begin = end;
  }
}

void ProcessGroup::broadcast(const std::vector<at::Tensor>& tensors, int root) {
  if (root < 0 || root >= impl_->place.world_size) {
    throw std::invalid_argument(fmt::format("broadcast: root {} is not a rank of {}", root, impl_->place.world_size));
  }
  torch::NoGradGuard no_grad;
  c10d::BroadcastOptions options;
  options.rootRank = root;
  options.timeout = impl_->options.timeout;
  for (const at::Tensor& t : tensors) {
    std::vector<at::Tensor> one = {t.is_contiguous() ? t : t.contiguous()};
    impl_->run([&] { return impl_->group->broadcast(one, options); }, "broadcast");
    if (!one[0].is_same(t)) t.copy_(one[0]);
  }
}

void ProcessGroup::barrier() {
  impl_->run([&] { return impl_->group->barrier(); }, "barrier");
}

}  // namespace ivrl::agents
