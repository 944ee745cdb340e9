// gtest main for torch test binaries: tests whose name ends in _CUDA run only where a CUDA device is
// usable; elsewhere they are filtered out, which is said when tests run (not when the build lists them).

#include <gtest/gtest.h>
#include <torch/cuda.h>

#include <cstdio>
#include <string>

#include "core/allocator.h"

int main(int argc, char** argv) {
  ivrl::configure_allocator();  // as every executable does: keeps large tensor temporaries off mmap/munmap
  ::testing::InitGoogleTest(&argc, argv);
  if (!torch::cuda::is_available()) {
    std::string& filter = ::testing::GTEST_FLAG(filter);
    filter += filter.find('-') == std::string::npos ? "-*_CUDA:*_CUDA/*" : ":*_CUDA:*_CUDA/*";
    if (!::testing::GTEST_FLAG(list_tests))
      std::fprintf(stderr, "ivrl: no CUDA device; tests named *_CUDA are skipped\n");
  }
  return RUN_ALL_TESTS();
}
