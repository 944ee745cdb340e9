#pragma once
// Seeding and random numbers. One run seed fans out into independent per-component streams through
// SplitMix64; each stream is a xoshiro256** generator owned by exactly one component (no shared RNG, no
// std::random_device). Results are identical on every platform: no std:: distributions are used.

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

namespace ivrl {

/// SplitMix64's output function: a bijective 64-bit mixer.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27U)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31U);
}

/// Seed of the independent stream number `stream` of `seed` (e.g. env i of a VectorEnv).
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  return mix64(mix64(seed) ^ mix64(stream ^ 0x6a09e667f3bcc909ULL));
}

/// Seed of the stream named `component` of `seed` (e.g. "envs", "agent", "eval"); FNV-1a over the name.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::string_view component) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (char c : component) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return derive_seed(seed, hash);
}

/// xoshiro256** (Blackman & Vigna): fast, 256-bit state, passes BigCrush. Satisfies
/// UniformRandomBitGenerator, so it also drives std::shuffle.
class Rng {
 public:
  using result_type = std::uint64_t;
  using State = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  /// Restarts the stream from `seed` (the state is filled by SplitMix64, never all zero).
  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& word : state_) {
      word = mix64(x);
      x += 0x9e3779b97f4a7c15ULL;
    }
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17U;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  std::uint64_t operator()() { return next_u64(); }
  static constexpr std::uint64_t min() { return 0; }
  static constexpr std::uint64_t max() { return std::numeric_limits<std::uint64_t>::max(); }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11U) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform float in [0, 1) with 24 random bits.
  float uniform_float() { return static_cast<float>(next_u64() >> 40U) * 0x1.0p-24F; }
  /// Uniform integer in [0, n), unbiased (Lemire's multiply-and-reject); n must be > 0.
  std::uint32_t below(std::uint32_t n);
  /// Uniform integer in [lo, hi], both inclusive; requires lo ≤ hi.
  int uniform_int(int lo, int hi) { return lo + static_cast<int>(below(static_cast<std::uint32_t>(hi - lo) + 1U)); }
  /// Standard normal sample (Marsaglia's polar method, no cached spare so the state stays 256 bits).
  double normal();

  const State& state() const { return state_; }
  void set_state(const State& state) { state_ = state; }
  friend bool operator==(const Rng& a, const Rng& b) { return a.state_ == b.state_; }
  friend bool operator!=(const Rng& a, const Rng& b) { return !(a == b); }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << static_cast<unsigned>(k)) | (x >> static_cast<unsigned>(64 - k));
  }
  State state_{};
};

}  // namespace ivrl
