#pragma once
// Area-average resizing of 8-bit planes in fixed point: each output pixel is the mean of the source area it
// covers, fractional pixels weighted by their overlap (OpenCV's INTER_AREA, within one grey level), with the
// weights computed once per (source size, output size) and no allocation per call (cv::resize allocates and
// runs its float path for non-integer factors). The paper preset's frame pipeline (640x480 RGB, crop to
// 520x440, 84x84): 1,190 -> 1,578 agent steps/s with it (`ivrl-bench env --config` with that pipeline).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ivrl::envs {

class AreaResizer {
 public:
  /// Sizes in pixels, each in [1, 16384]; throws std::invalid_argument otherwise.
  AreaResizer(int src_width, int src_height, int dst_width, int dst_height);

  /// Resizes the plane at `src` (rows `src_stride` bytes apart) into the contiguous plane `dst`
  /// (dst_height rows of dst_width bytes).
  void resize(const std::uint8_t* src, std::size_t src_stride, std::uint8_t* dst);

 private:
  /// One source pixel's share of one output pixel, in 1/65536ths (1 to 65536); the shares of an output pixel
  /// sum to exactly 65536.
  struct Tap {
    int source;
    std::uint32_t weight;
  };
  /// The taps of every output pixel along one axis, and where each output's taps start.
  struct Axis {
    std::vector<Tap> taps;
    std::vector<std::size_t> first;  ///< output i's taps are taps[first[i], first[i + 1])
  };
  static Axis make_axis(int src, int dst);

  int src_height_;
  int dst_width_;
  int dst_height_;
  Axis x_;
  Axis y_;
  std::vector<std::uint16_t> rows_;  ///< the horizontal pass: src_height x dst_width, 8.8 fixed point
  std::vector<std::uint32_t> sum_;   ///< one output row's vertical sum
};

}  // namespace ivrl::envs
