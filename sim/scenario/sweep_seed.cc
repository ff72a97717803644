#include "sim/scenario/sweep_seed.h"

#include <cmath>
#include <numbers>

#include "sim/run/portable_random.h"

namespace wmr {
namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;  // 2^64 / golden ratio

}  // namespace

std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

std::uint64_t run_seed(std::uint64_t sweep_seed, std::uint64_t index) {
  return mix64(mix64(sweep_seed) + (index + 1) * kGolden) >> 1;
}

std::uint64_t SplitMix64::next() {
  state_ += kGolden;
  return mix64(state_);
}

double SplitMix64::uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double SplitMix64::standard_normal() {
  const double u1 = 1.0 - uniform01();  // (0, 1]: log stays finite
  return box_muller(u1, uniform01());
}

}  // namespace wmr
