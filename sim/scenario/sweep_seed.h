#pragma once

#include <cstdint>

namespace wmr {

/// The seed of run `index` of a sweep seeded `sweep_seed`: two rounds of the
/// splitmix64 finalizer, mix(mix(sweep_seed) + (index + 1) golden), shifted right by one
/// so that it fits the scenario's non-negative `seed` key (63 bits). Neighbouring
/// indices give unrelated seeds.
std::uint64_t run_seed(std::uint64_t sweep_seed, std::uint64_t index);

/// The splitmix64 finalizer (Steele, Lea and Flood 2014): a bijection of 64-bit words
/// whose every output bit depends on every input bit.
std::uint64_t mix64(std::uint64_t x);

/// A small, portable random stream (splitmix64): the same draws on every platform and
/// standard library, unlike std::normal_distribution.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [0, 1), 53 random bits.
  double uniform01();
  /// Standard normal (Box-Muller, one value per two uniforms).
  double standard_normal();

 private:
  std::uint64_t state_;
};

}  // namespace wmr
