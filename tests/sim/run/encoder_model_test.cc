// Tests the encoder model: quantisation, quadrature resolution, seeded faults, drawn
// the same way on every standard library.
#include "sim/run/encoder_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace wmr {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

TEST(EncoderModel, QuantisesToWholeCounts) {
  // 500 ppr with x4 decoding: 2000 counts per revolution (the paper's encoder).
  EncoderModel encoder(2000, 0.0, 0.0, 1, 0.0);
  EXPECT_EQ(encoder.read(kTwoPi), 2000);
  EXPECT_EQ(encoder.read(kTwoPi * 0.49999 / 2000), 0);  // half a count: still 0
  EXPECT_EQ(encoder.read(kTwoPi * 1.5 / 2000), 1);
  EXPECT_EQ(encoder.read(-kTwoPi * 0.5 / 2000), -1);  // floor, also backwards
  EXPECT_NEAR(encoder.counts_to_angle(2000), kTwoPi, 1e-12);
}

TEST(EncoderModel, MissedCountsFollowTheirProbability) {
  // Over 1e6 counts with p = 0.01, missed ~ Binomial(1e6, 0.01): mean 1e4, sd ~99.5.
  // Accept within 5 sd.
  EncoderModel encoder(2000, 0.0, 0.01, 7, 0.0);
  std::int64_t reading = 0;
  for (int i = 1; i <= 1000; ++i) reading = encoder.read(kTwoPi * (i * 1000.0 + 0.5) / 2000);
  const double missed = 1e6 - static_cast<double>(reading);
  EXPECT_NEAR(missed, 1e4, 5 * 99.5);
}

TEST(EncoderModel, NoiseIsSeededAndUnbiased) {
  EncoderModel a(2000, 2.0, 0.0, 42, 0.0);
  EncoderModel b(2000, 2.0, 0.0, 42, 0.0);
  double sum = 0.0;
  double sum_sq = 0.0;
  const int reads = 20000;
  for (int i = 0; i < reads; ++i) {
    const auto ra = a.read(kTwoPi * 0.5 / 2000);  // true count 0
    ASSERT_EQ(ra, b.read(kTwoPi * 0.5 / 2000));   // same seed, same readings
    sum += static_cast<double>(ra);
    sum_sq += static_cast<double>(ra) * static_cast<double>(ra);
  }
  // Rounded N(0, 2^2) has mean 0 and variance 4 + 1/12; the mean of 2e4 reads has
  // sd 2 / sqrt(2e4) = 0.014: accept 0.07 (5 sd); the variance within 10 %.
  EXPECT_NEAR(sum / reads, 0.0, 0.07);
  EXPECT_NEAR(sum_sq / reads, 4.0 + 1.0 / 12, 0.4);
}

TEST(EncoderModel, NoiseIsTheSameOnEveryStandardLibrary) {
  // The engine's output is fixed by the standard ([rand.predef]: the 10000th draw of a
  // default-seeded mt19937_64 is 9981545732273789042); std::normal_distribution is not,
  // so the readings are rebuilt here from the engine alone: u = top 53 bits / 2^53,
  // z = sqrt(-2 ln(1 - u1)) cos(2 pi u2), reading = llround(sigma z) for true count 0.
  std::mt19937_64 reference;
  reference.discard(9999);
  ASSERT_EQ(reference(), 9981545732273789042ULL);

  std::mt19937_64 engine(42);
  const auto u = [&engine] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  EncoderModel encoder(2000, 2.0, 0.0, 42, 0.0);
  for (int i = 0; i < 1000; ++i) {
    const double u1 = 1.0 - u();
    const double u2 = u();
    const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    ASSERT_EQ(encoder.read(kTwoPi * 0.5 / 2000), std::llround(2.0 * z)) << "read " << i;
  }
}

}  // namespace
}  // namespace wmr
