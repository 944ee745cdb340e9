#pragma once
// Area-average resizing of 8-bit planes in fixed point: each output pixel is the mean of the source area it
// covers, fractional pixels weighted by their overlap (OpenCV's INTER_AREA, within one grey level), with the
// weights computed once per (source size, output size) and no allocation per call (cv::resize allocates and
// runs its float path for non-integer factors). The paper preset's frame pipeline (640x480 RGB, crop to
// 520x440, 84x84): 1,190 -> 1,578 agent steps/s with it (`ivrl-bench env --config` with that pipeline), and
// its horizontal pass on a band of 8-pixel multiply-adds: 1.38-1.65x more (README, Performance).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ivrl::envs {

class AreaResizer {
 public:
  /// How the horizontal pass runs: kFastest uses the band where it can; kTaps always the taps' loop (the
  /// reference the band is tested against: both give the same bytes).
  enum class Kernel { kFastest, kTaps };

  /// Sizes in pixels, each in [1, 16384]; throws std::invalid_argument otherwise.
  AreaResizer(int src_width, int src_height, int dst_width, int dst_height, Kernel kernel = Kernel::kFastest);

  /// Resizes the plane at `src` (rows `src_stride` bytes apart) into the contiguous plane `dst`
  /// (dst_height rows of dst_width bytes).
  void resize(const std::uint8_t* src, std::size_t src_stride, std::uint8_t* dst);
  /// Whether the horizontal pass runs on the band (below).
  bool banded() const { return band_ > 0; }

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
  /// The horizontal taps as a band: every output reads kBand (a multiple of 8) consecutive source pixels from
  /// band_start_[i], with 16-bit weights (0 outside its taps). Made when each weight fits 15 bits (shrinks by
  /// more than 2x) and a row has kBand pixels; the same sums as the taps, a multiply-add per 8 pixels.
  void make_band(int src_width);
  /// The horizontal pass of one row with the taps, or with the band where there is one.
  void resize_row(const std::uint8_t* row, std::uint16_t* out) const;
  void resize_row_banded(const std::uint8_t* row, std::uint16_t* out) const;

  int src_height_;
  int dst_width_;
  int dst_height_;
  Axis x_;
  Axis y_;
  int band_ = 0;                            ///< pixels each output reads in the band (0: no band)
  std::vector<int> band_start_;             ///< per output, its first source pixel
  std::vector<std::int16_t> band_weights_;  ///< per output, band_ weights
  std::vector<std::uint16_t> rows_;         ///< the horizontal pass: src_height x dst_width, 8.8 fixed point
  std::vector<std::uint32_t> sum_;          ///< one output row's vertical sum
};

}  // namespace ivrl::envs
