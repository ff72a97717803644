#pragma once

#include <cstdint>
#include <random>

namespace wmr {

/// The encoders a scenario declares (one per drive wheel, each with its own seed).
struct EncoderConfig {
  int pulses_per_revolution{500};        // paper section 3: 500 ppr
  bool quadrature{true};                 // x4 decoding: 4 counts per pulse
  double noise_counts{0.0};              // std. dev. of Gaussian count noise [counts], >= 0
  double missed_count_probability{0.0};  // chance that one count step is missed [-], [0, 1)
};

/// An incremental wheel encoder: counts quantised from the true wheel angle,
///   counts = floor(angle / (2 pi) * counts_per_revolution),
/// counts_per_revolution = ppr (x4 with quadrature decoding: 500 ppr -> 2000 counts).
/// Faults, each seeded: a count step may be missed (lost for good, as a real missed
/// edge is) with a given probability, and each reading may carry Gaussian jitter
/// (not accumulated: a noisy read of a correct counter). Drawn through
/// portable_random.h, so a seed gives the same counts with every standard library.
class EncoderModel {
 public:
  /// REQUIRES: counts_per_revolution > 0, noise_counts >= 0,
  /// 0 <= missed_count_probability < 1.
  EncoderModel(int counts_per_revolution, double noise_counts, double missed_count_probability,
               std::uint64_t seed, double initial_angle);

  /// The counter value for the wheel's true angle [rad] now.
  std::int64_t read(double wheel_angle);

  /// Wheel angle [rad] that a count difference stands for.
  double counts_to_angle(std::int64_t counts) const;

  int counts_per_revolution() const { return counts_per_revolution_; }

 private:
  std::int64_t quantised(double wheel_angle) const;

  int counts_per_revolution_;
  double noise_counts_;
  double missed_count_probability_;
  std::mt19937_64 random_;
  std::int64_t last_true_counts_;
  std::int64_t missed_{0};  // counts lost so far (signed: lost while turning back count back)
};

}  // namespace wmr
