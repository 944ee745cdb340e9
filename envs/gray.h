#pragma once
// RGB to gray as OpenCV's 8-bit COLOR_RGB2GRAY computes it (BT.601 weights in 15-bit fixed point, rounded,
// OpenCV 4.6), so that gray made anywhere in ivrl is cv::cvtColor's to the bit.

#include <cstdint>

namespace ivrl::envs {

inline std::uint8_t gray_of_rgb(std::uint32_t r, std::uint32_t g, std::uint32_t b) {
  constexpr std::uint32_t kR = 9798;
  constexpr std::uint32_t kG = 19235;
  constexpr std::uint32_t kB = 3735;
  return static_cast<std::uint8_t>((kR * r + kG * g + kB * b + (1U << 14U)) >> 15U);
}

}  // namespace ivrl::envs
