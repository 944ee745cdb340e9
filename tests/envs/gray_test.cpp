#include "envs/gray.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <vector>

namespace ivrl::envs {
namespace {

TEST(Gray, IsOpenCvsRgbToGrayForEveryColour) {
  // All 2^24 colours as one 4096 x 4096 RGB image, converted by OpenCV and by gray_of_rgb.
  std::vector<std::uint8_t> rgb(std::size_t{3} << 24U);
  for (std::uint32_t i = 0; i < (1U << 24U); ++i) {
    rgb[3 * static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i >> 16U);
    rgb[3 * static_cast<std::size_t>(i) + 1] = static_cast<std::uint8_t>(i >> 8U);
    rgb[3 * static_cast<std::size_t>(i) + 2] = static_cast<std::uint8_t>(i);
  }
  cv::Mat gray;
  cv::cvtColor(cv::Mat(4096, 4096, CV_8UC3, rgb.data()), gray, cv::COLOR_RGB2GRAY);
  int differing = 0;
  for (std::uint32_t i = 0; i < (1U << 24U); ++i) {
    differing += gray.data[i] != gray_of_rgb(i >> 16U, (i >> 8U) & 255U, i & 255U) ? 1 : 0;
  }
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace ivrl::envs
