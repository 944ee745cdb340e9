#include "envs/area_resize.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    const int first = static_cast<int>(std::floor(begin));
    const int last = std::min(src, static_cast<int>(std::ceil(end)));  // one past the last source pixel
    // Each share is the difference of the rounded cumulative shares, the last cumulative pinned to 65536:
    // no share is negative or off by more than one 1/65536th, and they sum to exactly 65536 (flat stays flat).
    double covered = 0;
    std::uint32_t rounded_before = 0;
    for (int j = first; j < last; ++j) {
      covered += std::min<double>(j + 1, end) - std::max<double>(j, begin);
      const auto rounded =
          j + 1 == last ? 65536U : static_cast<std::uint32_t>(std::lround(std::min(1.0, covered / scale) * 65536.0));
      const std::uint32_t weight = rounded - std::min(rounded, rounded_before);
      rounded_before = std::max(rounded, rounded_before);
      if (weight > 0) axis.taps.push_back({j, weight});
    }
  }
  axis.first.push_back(axis.taps.size());
  return axis;
}

AreaResizer::AreaResizer(int src_width, int src_height, int dst_width, int dst_height, Kernel kernel)
    : src_height_(src_height), dst_width_(dst_width), dst_height_(dst_height) {
  constexpr int kMax = 16384;
  for (const int size : {src_width, src_height, dst_width, dst_height}) {
    if (size < 1 || size > kMax) throw std::invalid_argument("AreaResizer: sizes must be in [1, 16384]");
  }
  x_ = make_axis(src_width, dst_width);
  y_ = make_axis(src_height, dst_height);
  if (kernel == Kernel::kFastest) make_band(src_width);
  rows_.resize(static_cast<std::size_t>(src_height) * static_cast<std::size_t>(dst_width));
  sum_.resize(static_cast<std::size_t>(dst_width));
}

void AreaResizer::make_band(int src_width) {
  constexpr int kMaxBand = 32;
  int widest = 0;
  for (std::size_t i = 0; i + 1 < x_.first.size(); ++i) {
    const int first = x_.taps[x_.first[i]].source;
    widest = std::max(widest, x_.taps[x_.first[i + 1] - 1].source - first + 1);
  }
  const int band = (widest + 7) / 8 * 8;
  const bool weights_fit =
      std::all_of(x_.taps.begin(), x_.taps.end(), [](const Tap& tap) { return tap.weight < 32768U; });
  if (band > kMaxBand || band > src_width || !weights_fit) return;
  band_ = band;
  const auto outputs = static_cast<std::size_t>(dst_width_);
  band_start_.resize(outputs);
  band_weights_.assign(outputs * static_cast<std::size_t>(band), 0);
  for (std::size_t i = 0; i < outputs; ++i) {
    // Starts early enough that the band ends inside the row.
    const int start = std::min(x_.taps[x_.first[i]].source, src_width - band);
    band_start_[i] = start;
    for (std::size_t t = x_.first[i]; t < x_.first[i + 1]; ++t) {
      band_weights_[i * static_cast<std::size_t>(band) + static_cast<std::size_t>(x_.taps[t].source - start)] =
          static_cast<std::int16_t>(x_.taps[t].weight);
    }
  }
}

void AreaResizer::resize_row(const std::uint8_t* row, std::uint16_t* out) const {
  if (band_ > 0) {
    resize_row_banded(row, out);
    return;
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(dst_width_); ++i) {
    std::uint32_t acc = 0;
    for (std::size_t t = x_.first[i]; t < x_.first[i + 1]; ++t) acc += x_.taps[t].weight * row[x_.taps[t].source];
    out[i] = static_cast<std::uint16_t>((acc + 128U) >> 8U);
  }
}

void AreaResizer::resize_row_banded(const std::uint8_t* row, std::uint16_t* out) const {
  const auto band = static_cast<std::size_t>(band_);
  for (std::size_t i = 0; i < static_cast<std::size_t>(dst_width_); ++i) {
    const std::uint8_t* pixels = row + band_start_[i];
    const std::int16_t* weights = band_weights_.data() + i * band;
    // Integer sums are exact in any order: the same value as the taps' loop.
#if defined(__SSE2__)
    const __m128i zero = _mm_setzero_si128();
    __m128i sums = zero;
    for (std::size_t k = 0; k < band; k += 8) {
      const __m128i eight = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pixels + k)), zero);
      const __m128i w = _mm_loadu_si128(reinterpret_cast<const __m128i*>(weights + k));
      sums = _mm_add_epi32(sums, _mm_madd_epi16(eight, w));
    }
    sums = _mm_add_epi32(sums, _mm_shuffle_epi32(sums, _MM_SHUFFLE(1, 0, 3, 2)));
    sums = _mm_add_epi32(sums, _mm_shuffle_epi32(sums, _MM_SHUFFLE(2, 3, 0, 1)));
    const auto acc = static_cast<std::uint32_t>(_mm_cvtsi128_si32(sums));
#else
    std::uint32_t acc = 0;
    for (std::size_t k = 0; k < band; ++k) acc += static_cast<std::uint32_t>(weights[k]) * pixels[k];
#endif
    out[i] = static_cast<std::uint16_t>((acc + 128U) >> 8U);
  }
}

void AreaResizer::resize(const std::uint8_t* src, std::size_t src_stride, std::uint8_t* dst) {
  const auto out_w = static_cast<std::size_t>(dst_width_);
  // Horizontal: every source row to dst_width values in 8.8 fixed point (255 * 65536 fits 32 bits).
  for (int y = 0; y < src_height_; ++y) {
    resize_row(src + static_cast<std::size_t>(y) * src_stride, rows_.data() + static_cast<std::size_t>(y) * out_w);
  }
  // Vertical: 8.8 values times shares of at most 65536: at most 65280 * 65536 + 2^23 < 2^32, rounded to 8 bits.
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
