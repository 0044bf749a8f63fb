#pragma once
// Seeded random numbers owned by a run (same scenario + seed, same bytes). Each stream is
// SplitMix64 started from a hash of (seed, stream id), so an agent's draws depend only on the
// seed, its id and how often it drew, never on the order in which agents or threads run.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::sim {

/// SplitMix64's output function: a bijective 64-bit mix with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Stream ids of the different kinds of draws, so that e.g. turning noise on does not change
/// which beacons are lost.
enum class RandomPurpose : std::uint64_t { spawn = 1, position_noise = 2, radio_loss = 3, wind = 4, uplink_loss = 5, detection = 6 };

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, RandomPurpose purpose, std::uint64_t index = 0)
      : state_(mix64(mix64(seed + kGolden) ^ mix64((static_cast<std::uint64_t>(purpose) << 40) + index))) {}

  std::uint64_t next() { return mix64(state_ += kGolden); }

  /// Uniform on [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Two independent standard normal draws (Box–Muller).
  Vec2 normal2() {
    const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    return radius * Vec2(std::cos(angle), std::sin(angle));
  }

 private:
  static constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
  std::uint64_t state_;
};

/// One uniform draw on [0, 1) that is a pure function of its keys (for per-link radio loss).
constexpr double uniform_from_keys(std::uint64_t seed, RandomPurpose purpose, std::uint64_t a, std::uint64_t b,
                                   std::uint64_t c) {
  std::uint64_t h = mix64(seed ^ (static_cast<std::uint64_t>(purpose) << 56));
  h = mix64(h ^ a);
  h = mix64(h ^ (b + 0x632be59bd9b4e019ULL));
  h = mix64(h ^ (c + 0x8cb92ba72f3d8dd7ULL));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace voroswarm::sim
