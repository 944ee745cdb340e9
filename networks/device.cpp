#include "networks/device.h"

#include <dlfcn.h>

#include <c10/core/impl/DeviceGuardImplInterface.h>
#include <fmt/format.h>
#include <torch/torch.h>

#include <cstring>

#include "core/error.h"

namespace ivrl::networks {

namespace {

// "" when a tiny computation runs on the first GPU; else why not (a visible GPU can still be unusable: busy
// in exclusive mode, full, or of a compute capability this build has no kernels for).
std::string gpu_problem() {
  try {
    (void)torch::ones({1}, torch::kCUDA).sum().item<float>();
    return "";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    return what.substr(0, what.find('\n'));
  }
}

}  // namespace

torch::Device resolve_device(const std::string& name) {
  if (name == "cpu") return torch::kCPU;
  if (name == "cuda" || name == "auto") {
    if (!torch::cuda::is_available()) {
      if (name == "auto") return torch::kCPU;
      throw Error(
          "--device cuda: no CUDA device is usable (this LibTorch build has no CUDA or no GPU is present); use "
          "--device cpu, or build ivrl against a CUDA LibTorch with -DCMAKE_PREFIX_PATH");
    }
    const std::string problem = gpu_problem();
    if (problem.empty()) return torch::kCUDA;
    if (name == "auto") {
      fmt::print(stderr, "--device auto: the GPU is visible but not usable ({}); training on the CPU\n", problem);
      return torch::kCPU;
    }
    throw Error(fmt::format("--device cuda: the GPU is visible but not usable ({}); use --device cpu", problem));
  }
  throw Error(fmt::format("--device {}: unknown device; choose one of: cpu, cuda, auto", name));
}

torch::Device device_for_rank(torch::Device device, int local_rank) {
  if (!device.is_cuda()) return device;
  const auto gpus = static_cast<int>(torch::cuda::device_count());
  if (gpus < 1) return device;
  return {torch::kCUDA, static_cast<c10::DeviceIndex>(local_rank % gpus)};
}

void make_current(torch::Device device) {
  if (device.is_cuda()) c10::impl::getDeviceGuardImpl(c10::DeviceType::CUDA)->setDevice(device);
}

void configure_torch(int num_threads) {
  if (num_threads < 1) throw Error(fmt::format("torch threads = {}: must be at least 1", num_threads));
  torch::set_num_threads(num_threads);
  // Debian's LibTorch calls whatever libblas.so.3 is; OpenBLAS keeps its own thread pool, which torch's
  // setting does not reach. Its idle threads spin in sched_yield against torch's spinning OpenMP workers on
  // the same cores, so it gets one thread and torch's threads do the parallel work: a Nature-CNN batch-256
  // training step on 2 cores takes 83 ms instead of 123-152 ms (`ivrl-bench train`).
  if (void* symbol = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) {
    void (*set_threads)(int) = nullptr;
    std::memcpy(&set_threads, &symbol, sizeof(set_threads));
    set_threads(1);
  }
  at::globalContext().setFlushDenormal(true);
}

}  // namespace ivrl::networks
