#include "core/rng.h"

#include <cmath>

namespace ivrl {

std::uint32_t Rng::below(std::uint32_t n) {
  std::uint64_t product = static_cast<std::uint64_t>(static_cast<std::uint32_t>(next_u64() >> 32U)) * n;
  auto low = static_cast<std::uint32_t>(product);
  if (low < n) {
    const std::uint32_t threshold = (0U - n) % n;
    while (low < threshold) {
      product = static_cast<std::uint64_t>(static_cast<std::uint32_t>(next_u64() >> 32U)) * n;
      low = static_cast<std::uint32_t>(product);
    }
  }
  return static_cast<std::uint32_t>(product >> 32U);
}

double Rng::normal() {
  while (true) {
    const double u = uniform(-1.0, 1.0);
    const double v = uniform(-1.0, 1.0);
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

}  // namespace ivrl
