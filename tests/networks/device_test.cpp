#include "networks/device.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "core/error.h"

namespace ivrl::networks {
namespace {

TEST(Device, CpuAndAutoResolve) {
  EXPECT_EQ(resolve_device("cpu"), torch::Device(torch::kCPU));
  const torch::Device picked = resolve_device("auto");
  EXPECT_EQ(picked.is_cuda(), torch::cuda::is_available());
}

TEST(Device, CudaWithoutAGpuIsAnErrorNamingTheBuild) {
  if (torch::cuda::is_available()) GTEST_SKIP() << "a GPU is present";
  try {
    resolve_device("cuda");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("--device cuda"), std::string::npos) << message;
    EXPECT_NE(message.find("LibTorch"), std::string::npos) << message;
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
}

TEST(Device, UnknownNameIsAnError) {
  try {
    resolve_device("gpu");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--device gpu: unknown device; choose one of: cpu, cuda, auto");
  }
}

TEST(Device, ConfigureTorchSetsThreads) {
  configure_torch(1);
  EXPECT_EQ(torch::get_num_threads(), 1);
  EXPECT_THROW(configure_torch(0), Error);
}

TEST(Device, ARankKeepsTheCpu) {
  EXPECT_EQ(device_for_rank(torch::kCPU, 0), torch::Device(torch::kCPU));
  EXPECT_EQ(device_for_rank(torch::kCPU, 3), torch::Device(torch::kCPU));
}

// The ranks of one machine spread over its GPUs: LOCAL_RANK modulo the GPUs present.
TEST(Device, RanksSpreadOverTheGpus_CUDA) {
  if (!torch::cuda::is_available()) GTEST_SKIP() << "needs a GPU";
  const auto gpus = static_cast<int>(torch::cuda::device_count());
  for (int rank = 0; rank < 2 * gpus; ++rank) {
    const torch::Device device = device_for_rank(torch::kCUDA, rank);
    EXPECT_TRUE(device.is_cuda());
    EXPECT_EQ(device.index(), rank % gpus) << rank;
    make_current(device);
    EXPECT_EQ(torch::ones({1}, torch::kCUDA).device().index(), rank % gpus) << rank;  // plain "cuda" lands there
  }
  make_current({torch::kCUDA, 0});
}

TEST(Device, MakingTheCpuCurrentChangesNothing) {
  EXPECT_NO_THROW(make_current(torch::kCPU));
}

TEST(Device, ResolvesAndComputes_CUDA) {
  const torch::Device device = resolve_device("cuda");
  EXPECT_TRUE(device.is_cuda());
  const torch::Tensor x = torch::ones({4}, torch::TensorOptions().device(device));
  EXPECT_FLOAT_EQ(x.sum().item<float>(), 4.F);
}

}  // namespace
}  // namespace ivrl::networks
