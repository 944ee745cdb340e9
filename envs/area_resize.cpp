#include "envs/area_resize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ivrl::envs {

AreaResizer::Axis AreaResizer::make_axis(int src, int dst) {
  Axis axis;
  axis.first.reserve(static_cast<std::size_t>(dst) + 1);
  const double scale = static_cast<double>(src) / dst;  // source pixels per output pixel
  for (int i = 0; i < dst; ++i) {
    axis.first.push_back(axis.taps.size());
    const double begin = i * scale;
    const double end = std::min<double>(src, (i + 1) * scale);
    std::uint32_t total = 0;
    std::size_t largest = axis.taps.size();
    for (int j = static_cast<int>(std::floor(begin)); j < end; ++j) {
      const double overlap = std::min<double>(j + 1, end) - std::max<double>(j, begin);
      const auto weight = static_cast<std::uint32_t>(std::lround(overlap / scale * 65536.0));
      if (weight == 0) continue;
      if (largest == axis.taps.size() || weight > axis.taps[largest].weight) largest = axis.taps.size();
      axis.taps.push_back({j, weight});
      total += weight;
    }
    // Rounding leaves the sum a few 1/65536ths off: the largest share takes the difference, so a flat
    // area stays exactly flat.
    axis.taps[largest].weight += 65536U - total;
  }
  axis.first.push_back(axis.taps.size());
  return axis;
}

AreaResizer::AreaResizer(int src_width, int src_height, int dst_width, int dst_height)
    : src_height_(src_height), dst_width_(dst_width), dst_height_(dst_height) {
  constexpr int kMax = 16384;
  for (const int size : {src_width, src_height, dst_width, dst_height}) {
    if (size < 1 || size > kMax) throw std::invalid_argument("AreaResizer: sizes must be in [1, 16384]");
  }
  x_ = make_axis(src_width, dst_width);
  y_ = make_axis(src_height, dst_height);
  rows_.resize(static_cast<std::size_t>(src_height) * static_cast<std::size_t>(dst_width));
  sum_.resize(static_cast<std::size_t>(dst_width));
}

void AreaResizer::resize(const std::uint8_t* src, std::size_t src_stride, std::uint8_t* dst) {
  const auto out_w = static_cast<std::size_t>(dst_width_);
  // Horizontal: every source row to dst_width values in 8.8 fixed point (255 * 65536 fits 32 bits).
  for (int y = 0; y < src_height_; ++y) {
    const std::uint8_t* row = src + static_cast<std::size_t>(y) * src_stride;
    std::uint16_t* out = rows_.data() + static_cast<std::size_t>(y) * out_w;
    for (std::size_t i = 0; i < out_w; ++i) {
      std::uint32_t acc = 0;
      for (std::size_t t = x_.first[i]; t < x_.first[i + 1]; ++t) {
        acc += x_.taps[t].weight * row[x_.taps[t].source];
      }
      out[i] = static_cast<std::uint16_t>((acc + 128U) >> 8U);
    }
  }
  // Vertical: 8.8 values times 16-bit shares, at most 65280 * 65536 + 2^23 < 2^32, rounded to 8 bits.
  for (int j = 0; j < dst_height_; ++j) {
    std::fill(sum_.begin(), sum_.end(), 1U << 23U);
    for (std::size_t t = y_.first[static_cast<std::size_t>(j)]; t < y_.first[static_cast<std::size_t>(j) + 1]; ++t) {
      const std::uint32_t weight = y_.taps[t].weight;
      const std::uint16_t* row = rows_.data() + static_cast<std::size_t>(y_.taps[t].source) * out_w;
      for (std::size_t i = 0; i < out_w; ++i) sum_[i] += weight * row[i];
    }
    std::uint8_t* out = dst + static_cast<std::size_t>(j) * out_w;
    for (std::size_t i = 0; i < out_w; ++i) out[i] = static_cast<std::uint8_t>(sum_[i] >> 24U);
  }
}

}  // namespace ivrl::envs
