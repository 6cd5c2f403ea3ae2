#pragma once
// A small counter-seeded random stream for the simulated detector: the same
// key gives the same numbers on every platform (no std:: distributions,
// whose output differs between standard libraries), and no global state.
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "stegnav/perception/detection.hpp"

namespace stegnav::perception {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// splitmix64 folded over the values, in order.
inline std::uint64_t mix_keys(std::initializer_list<std::uint64_t> values) {
  std::uint64_t h = 0x6a09e667f3bcc909ULL;
  for (std::uint64_t v : values) h = splitmix64(h ^ v);
  return h;
}

class NoiseRng {
 public:
  // One stream per (key, stream): `stream` separates instances and the
  // false-positive draw of the same view.
  NoiseRng(const NoiseKey& key, std::uint64_t stream) {
    std::uint64_t h = splitmix64(key.seed);
    h = splitmix64(h ^ key.episode);
    h = splitmix64(h ^ ((static_cast<std::uint64_t>(key.step) << 32) | key.view));
    state_ = splitmix64(h ^ stream);
  }

  // A stream from a hash of its own (mix_keys): for what is drawn once per
  // scene, instance or pair rather than per view.
  static NoiseRng from_hash(std::uint64_t hash) {
    NoiseRng rng;
    rng.state_ = hash;
    return rng;
  }

  // uniform in [0, 1)
  double uniform() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return static_cast<double>(splitmix64(state_) >> 11) * 0x1.0p-53;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // standard normal (Box-Muller)
  double normal() {
    const double u1 = 1.0 - uniform();  // in (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  // Poisson(mean) by Knuth's product of uniforms (mean is small here)
  int poisson(double mean) {
    const double limit = std::exp(-mean);
    int count = 0;
    for (double product = uniform(); product > limit; product *= uniform()) ++count;
    return count;
  }

 private:
  NoiseRng() = default;
  std::uint64_t state_ = 0;
};

}  // namespace stegnav::perception
