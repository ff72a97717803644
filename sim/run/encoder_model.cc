#include "sim/run/encoder_model.h"

#include <cmath>
#include <numbers>

#include "sim/run/portable_random.h"

namespace wmr {

EncoderModel::EncoderModel(int counts_per_revolution, double noise_counts,
                           double missed_count_probability, std::uint64_t seed,
                           double initial_angle)
    : counts_per_revolution_(counts_per_revolution),
      noise_counts_(noise_counts),
      missed_count_probability_(missed_count_probability),
      random_(seed),
      last_true_counts_(0) {
  last_true_counts_ = quantised(initial_angle);
}

std::int64_t EncoderModel::quantised(double wheel_angle) const {
  return static_cast<std::int64_t>(
      std::floor(wheel_angle / (2.0 * std::numbers::pi) * counts_per_revolution_));
}

std::int64_t EncoderModel::read(double wheel_angle) {
  const std::int64_t true_counts = quantised(wheel_angle);
  const std::int64_t delta = true_counts - last_true_counts_;
  last_true_counts_ = true_counts;
  if (missed_count_probability_ > 0.0 && delta != 0) {
    const std::int64_t lost =
        binomial(random_, delta < 0 ? -delta : delta, missed_count_probability_);
    missed_ += delta < 0 ? -lost : lost;
  }
  std::int64_t reading = true_counts - missed_;
  if (noise_counts_ > 0.0) {
    reading += static_cast<std::int64_t>(std::llround(noise_counts_ * standard_normal(random_)));
  }
  return reading;
}

double EncoderModel::counts_to_angle(std::int64_t counts) const {
  return static_cast<double>(counts) * 2.0 * std::numbers::pi / counts_per_revolution_;
}

}  // namespace wmr
