#pragma once

#include <cstdint>
#include <random>

namespace wmr {

/// Draws that are the same on every platform and standard library, from a
/// std::mt19937_64 (whose output the C++ standard fixes bit for bit). The standard's
/// distributions (std::normal_distribution, std::binomial_distribution) are not
/// specified to the draw, so a seed would not give the same run everywhere.

/// Uniform in [0, 1): the top 53 bits of one draw.
double uniform01(std::mt19937_64& random);

/// A standard normal value by Box-Muller from two uniforms u1 in (0, 1], u2 in [0, 1):
///   z = sqrt(-2 ln u1) cos(2 pi u2).
double box_muller(double u1, double u2);

/// A standard normal value (Box-Muller, two draws).
double standard_normal(std::mt19937_64& random);

/// The number of successes in `trials` independent trials of chance `p` (one draw per
/// trial). REQUIRES: trials >= 0, 0 <= p <= 1.
std::int64_t binomial(std::mt19937_64& random, std::int64_t trials, double p);

}  // namespace wmr
