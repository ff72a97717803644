#include "sim/run/portable_random.h"

#include <cmath>
#include <numbers>

namespace wmr {

double uniform01(std::mt19937_64& random) {
  return static_cast<double>(random() >> 11) * 0x1.0p-53;
}

double box_muller(double u1, double u2) {
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double standard_normal(std::mt19937_64& random) {
  const double u1 = 1.0 - uniform01(random);  // (0, 1]: the log stays finite
  return box_muller(u1, uniform01(random));
}

std::int64_t binomial(std::mt19937_64& random, std::int64_t trials, double p) {
  std::int64_t successes = 0;
  for (std::int64_t i = 0; i < trials; ++i) successes += uniform01(random) < p ? 1 : 0;
  return successes;
}

}  // namespace wmr
