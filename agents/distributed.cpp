#include "agents/distributed.h"

#include <glog/logging.h>

#include <fmt/format.h>
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#ifdef USE_C10D_NCCL
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif
#include <signal.h>

#include <torch/torch.h>
#include <torch/version.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>

#include "core/error.h"
#include "core/memory.h"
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

// A CPU uint8 view of `bytes` (no copy; `bytes` outlives it).
at::Tensor view_of(const std::string& bytes) {
  return torch::from_blob(const_cast<char*>(bytes.data()), {static_cast<std::int64_t>(bytes.size())}, torch::kUInt8);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

bool nccl_compiled() {
#ifdef USE_C10D_NCCL
  return true;
#else
  return false;
#endif
}

DistBackend choose_backend(const std::string& name, bool cuda_device) {
  if (name == "gloo") return DistBackend::kGloo;
  if (name == "auto") return cuda_device && nccl_compiled() ? DistBackend::kNccl : DistBackend::kGloo;
  if (name == "nccl") {
    if (!nccl_compiled()) {
      throw ConfigError(
          "--dist-backend nccl: this LibTorch was built without CUDA and NCCL; use --dist-backend gloo (or auto)");
    }
    if (!cuda_device) throw ConfigError("--dist-backend nccl: needs --set device=cuda; use gloo on the CPU");
    return DistBackend::kNccl;
  }
  throw ConfigError(fmt::format("--dist-backend '{}': expected gloo, nccl or auto", printable(name)));
}

int master_port_from(const char* value) {
  return parse_variable("MASTER_PORT", value, 1, 65535);
}

WorldPlace world_place_from(const std::function<const char*(const char*)>& lookup) {
  WorldPlace place;
  const char* rank = lookup("RANK");
  const char* world = lookup("WORLD_SIZE");
  if (world == nullptr) {
    if (rank != nullptr)
      throw ConfigError("environment variable RANK is set but WORLD_SIZE is not; set both, or neither");
    return place;  // a single process: the rendezvous variables are not read
  }
  place.world_size = parse_variable("WORLD_SIZE", world, 1, kMaxWorldSize);
  if (rank == nullptr && place.world_size > 1) {
    throw ConfigError(fmt::format("WORLD_SIZE={} but RANK is not set; give every process its RANK", place.world_size));
  }
  place.rank = rank == nullptr ? 0 : parse_variable("RANK", rank, 0, place.world_size - 1);
  if (const char* local = lookup("LOCAL_RANK"))
    place.local_rank = parse_variable("LOCAL_RANK", local, 0, kMaxWorldSize - 1);
  if (const char* local_world = lookup("LOCAL_WORLD_SIZE"))
    place.local_world_size = parse_variable("LOCAL_WORLD_SIZE", local_world, 1, place.world_size);
  if (const char* port = lookup("MASTER_PORT")) place.master_port = master_port_from(port);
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

// What ProcessGroupGloo/NCCL derive from: c10d::ProcessGroup in LibTorch 1.x, c10d::Backend from 2.0 (the
// collectives used here exist on both; only 1.13 is built and tested here).
#if TORCH_VERSION_MAJOR >= 2
using Collectives = c10d::Backend;
#else
using Collectives = c10d::ProcessGroup;
#endif

struct ProcessGroup::Impl {
  WorldPlace place;
  ProcessGroupOptions options;
  c10::intrusive_ptr<c10d::TCPStore> store;
  c10::intrusive_ptr<Collectives> control;  ///< Gloo: flags, sums, bytes (CPU tensors)
  c10::intrusive_ptr<Collectives> data;     ///< the backend's: gradients and parameters
  double gradient_seconds = 0;
  std::vector<std::int64_t> checked_layout;  ///< the gradient layout the ranks last agreed on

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

  // Sends `bytes` to rank `to` on the control group: its size, then its contents.
  void send_bytes(const std::string& bytes, int to) const {
    std::vector<at::Tensor> size = {torch::tensor({static_cast<std::int64_t>(bytes.size())}, torch::kInt64)};
    run([&] { return control->send(size, to, 0); }, "transfer of a rank's state");
    if (bytes.empty()) return;
    std::vector<at::Tensor> payload = {view_of(bytes)};
    run([&] { return control->send(payload, to, 1); }, "transfer of a rank's state");
  }

  // Receives what send_bytes sent from rank `from`; a size beyond the memory available throws Error.
  std::string receive_bytes(int from) const {
    std::vector<at::Tensor> size = {torch::zeros({1}, torch::kInt64)};
    run([&] { return control->recv(size, from, 0); }, "transfer of a rank's state");
    const std::int64_t n = size[0].item<std::int64_t>();
    if (n < 0 || static_cast<std::uint64_t>(n) > available_memory_bytes()) {
      throw Error(
          fmt::format("rank {} of {}: rank {} announced {} bytes of state, more than the {} of memory available",
                      place.rank, place.world_size, from, n, format_bytes(available_memory_bytes())),
          kExitFailure);
    }
    std::string bytes(static_cast<std::size_t>(n), '\0');
    if (n == 0) return bytes;
    std::vector<at::Tensor> payload = {view_of(bytes)};
    run([&] { return control->recv(payload, from, 1); }, "transfer of a rank's state");
    return bytes;
  }
};

ProcessGroup::ProcessGroup(const WorldPlace& place, const ProcessGroupOptions& options)
    : impl_(std::make_unique<Impl>()) {
  // c10d also logs its failures through glog, several lines each; they come back here as exceptions and
  // leave as one-line errors, so its log keeps only fatal lines.
  FLAGS_minloglevel = std::max(FLAGS_minloglevel, static_cast<std::int32_t>(google::GLOG_FATAL));
  // A peer that dies closes its sockets: a write to one must fail (EPIPE, then this rank's one-line error),
  // not kill this process with SIGPIPE (it did, now and then, in ProcessGroup.ARankThatDies...).
  struct sigaction on_pipe {};
  if (::sigaction(SIGPIPE, nullptr, &on_pipe) == 0 && on_pipe.sa_handler == SIG_DFL) ::signal(SIGPIPE, SIG_IGN);
  impl_->place = place;
  impl_->options = options;
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<std::uint16_t>(place.master_port);
    store_options.isServer = place.rank == 0;
    store_options.numWorkers = static_cast<std::size_t>(place.world_size);
    store_options.waitWorkers = false;  // counted below, against one deadline
    store_options.timeout = options.timeout;
    const auto deadline = std::chrono::steady_clock::now() + options.timeout;
    impl_->store = c10::make_intrusive<c10d::TCPStore>(place.master_addr, store_options);
    // Every rank must agree on the world's size before it counts itself in (Gloo's own setup fails on a
    // mismatch with a message about addresses).
    const std::string size = std::to_string(place.world_size);
    if (place.rank == 0) {
      impl_->store->set("ivrl/world_size", std::vector<std::uint8_t>(size.begin(), size.end()));
    } else {
      const std::vector<std::uint8_t> stored = impl_->store->get("ivrl/world_size");
      const std::string rank0_size(stored.begin(), stored.end());
      if (rank0_size != size) {
        throw ConfigError(
            fmt::format("rank {}: environment variable WORLD_SIZE={} where rank 0 has {}; launch "
                        "every rank with the same WORLD_SIZE",
                        place.rank, size, printable(rank0_size)));
      }
    }
    // Every rank counts itself in; rank 0 waits until all have, or the timeout (c10d's own wait returns at
    // the timeout either way, and Gloo's setup would then wait as long again for ranks that never came).
    impl_->store->add("ivrl/joined", 1);
    while (place.rank == 0 && impl_->store->add("ivrl/joined", 0) < place.world_size) {
      if (std::chrono::steady_clock::now() >= deadline) {
        throw std::runtime_error(
            fmt::format("{} of {} ranks reached the store", impl_->store->add("ivrl/joined", 0), place.world_size));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    auto gloo = c10d::ProcessGroupGloo::Options::create(options.timeout);
    // As torch.distributed: the interface GLOO_SOCKET_IFNAME names, else the address this host's name resolves to.
    const char* interface = std::getenv("GLOO_SOCKET_IFNAME");
    if (interface != nullptr && *interface != '\0') {
      try {
        gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(interface));
      } catch (const std::exception& e) {
        throw ConfigError(
            fmt::format("environment variable GLOO_SOCKET_IFNAME='{}': {}; name one of this host's "
                        "network interfaces (ip -brief link) or unset it",
                        printable(interface), first_line(e)));
      }
    } else {
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    }
    gloo->threads = 1;  // one collective at a time; the learners' own threads do the compute
    impl_->control = c10::make_intrusive<c10d::ProcessGroupGloo>(
        c10::make_intrusive<c10d::PrefixStore>("gloo", impl_->store), place.rank, place.world_size, gloo);
    impl_->data = impl_->control;
#ifdef USE_C10D_NCCL
    if (options.backend == DistBackend::kNccl) {
      // Without blocking wait, NCCL's wait() returns at once and a dead peer hangs the next host read for
      // ever instead of failing within the timeout (both names: LibTorch 1.x and 2.x; a user's setting wins).
      ::setenv("NCCL_BLOCKING_WAIT", "1", 0);
      ::setenv("TORCH_NCCL_BLOCKING_WAIT", "1", 0);
      auto nccl = c10d::ProcessGroupNCCL::Options::create();
      nccl->timeout = options.timeout;
      impl_->data = c10::make_intrusive<c10d::ProcessGroupNCCL>(
          c10::make_intrusive<c10d::PrefixStore>("nccl", impl_->store), place.rank, place.world_size, nccl);
    }
#else
    if (options.backend == DistBackend::kNccl) throw ConfigError("this build has no NCCL; use the gloo backend");
#endif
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
  // Checked once per layout: an algorithm's gradients keep theirs from one update to the next.
  if (impl_->checked_layout == std::vector<std::int64_t>{count, elements}) return;
  std::vector<at::Tensor> sums = {torch::tensor({count, elements, count * count, elements * elements}, torch::kInt64)};
  impl_->run([&] { return impl_->control->allreduce(sums); }, "gradient layout check");
  const std::int64_t n = impl_->place.world_size;
  const auto s = sums[0].accessor<std::int64_t, 1>();
  if (s[0] != n * count || s[1] != n * elements || s[2] != n * count * count || s[3] != n * elements * elements) {
    throw Error(fmt::format("rank {} of {}: the ranks' gradients differ ({} defined, {} elements here): every rank "
                            "must run the same algorithm on the same network",
                            impl_->place.rank, impl_->place.world_size, count, elements),
                kExitFailure);
  }
  impl_->checked_layout = {count, elements};
}

void ProcessGroup::average_gradients(const std::vector<at::Tensor>& params) {
  const auto start = std::chrono::steady_clock::now();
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
    const at::Tensor flat = torch::cat(flat_parts);
    // Gloo all-reduces CPU tensors here (Debian's LibTorch has no CUDA); a CUDA bucket goes through the CPU.
    const bool staged = options_backend_is_gloo() && flat.is_cuda();
    std::vector<at::Tensor> bucket = {staged ? flat.cpu() : flat};
    impl_->run([&] { return impl_->data->allreduce(bucket); }, "gradient all-reduce");
    if (staged) bucket[0] = bucket[0].to(flat.device());
    bucket[0].mul_(scale);
    std::int64_t offset = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const std::int64_t n = grads[i].numel();
      grads[i].copy_(bucket[0].narrow(0, offset, n).view_as(grads[i]));
      offset += n;
    }
    begin = end;
  }
  impl_->gradient_seconds += seconds_since(start);
}

void ProcessGroup::broadcast(const std::vector<at::Tensor>& tensors, int root) {
  check_root(root);
  torch::NoGradGuard no_grad;
  c10d::BroadcastOptions options;
  options.rootRank = root;
  options.timeout = impl_->options.timeout;
  for (const at::Tensor& t : tensors) {
    const bool staged = options_backend_is_gloo() && t.is_cuda();
    std::vector<at::Tensor> one = {staged ? t.cpu() : (t.is_contiguous() ? t : t.contiguous())};
    impl_->run([&] { return impl_->data->broadcast(one, options); }, "broadcast");
    if (!one[0].is_same(t)) t.copy_(one[0]);
  }
}

void ProcessGroup::barrier() {
  impl_->run([&] { return impl_->control->barrier(); }, "barrier");
}

bool ProcessGroup::options_backend_is_gloo() const {
  return impl_->options.backend == DistBackend::kGloo;
}

void ProcessGroup::sum(std::vector<double>& values) {
  std::vector<at::Tensor> t = {torch::tensor(values, torch::kFloat64)};
  impl_->run([&] { return impl_->control->allreduce(t); }, "sum of the ranks' statistics");
  const auto a = t[0].accessor<double, 1>();
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = a[static_cast<std::int64_t>(i)];
}

bool ProcessGroup::any(bool flag) {
  std::vector<at::Tensor> t = {torch::tensor({flag ? 1 : 0}, torch::kInt64)};
  c10d::AllreduceOptions options;
  options.reduceOp = c10d::ReduceOp::MAX;
  impl_->run([&] { return impl_->control->allreduce(t, options); }, "agreement between the ranks");
  return t[0].item<std::int64_t>() != 0;
}

void ProcessGroup::broadcast_bytes(std::string& bytes, int root) {
  check_root(root);
  if (impl_->place.rank == root) {
    for (int r = 0; r < impl_->place.world_size; ++r) {
      if (r != root) impl_->send_bytes(bytes, r);
    }
  } else {
    bytes = impl_->receive_bytes(root);
  }
}

std::vector<std::string> ProcessGroup::gather_bytes(const std::string& bytes, int root) {
  check_root(root);
  if (impl_->place.rank != root) {
    impl_->send_bytes(bytes, root);
    return {};
  }
  std::vector<std::string> parts(static_cast<std::size_t>(impl_->place.world_size));
  for (int r = 0; r < impl_->place.world_size; ++r) {
    if (r != root) parts[static_cast<std::size_t>(r)] = impl_->receive_bytes(r);
  }
  return parts;
}

std::string ProcessGroup::scatter_bytes(const std::vector<std::string>& parts, int root) {
  check_root(root);
  if (impl_->place.rank != root) return impl_->receive_bytes(root);
  if (parts.size() != static_cast<std::size_t>(impl_->place.world_size)) {
    throw std::invalid_argument(
        fmt::format("scatter_bytes: {} parts for {} ranks", parts.size(), impl_->place.world_size));
  }
  for (int r = 0; r < impl_->place.world_size; ++r) {
    if (r != root) impl_->send_bytes(parts[static_cast<std::size_t>(r)], r);
  }
  return parts[static_cast<std::size_t>(root)];
}

double ProcessGroup::gradient_seconds() const {
  return impl_->gradient_seconds;
}

void ProcessGroup::check_root(int root) const {
  if (root < 0 || root >= impl_->place.world_size) {
    throw std::invalid_argument(fmt::format("root {} is not a rank of {}", root, impl_->place.world_size));
  }
}

}  // namespace ivrl::agents
