// Tests the command's acceleration and jerk limits against their definitions.
#include "controller/rate_limiter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wmr {
namespace {

constexpr double kPeriod = 0.1;  // [s]

TEST(RateLimiter, WithoutLimitsPassesEveryCommandBitForBit) {
  RateLimiter limiter(CommandRateLimits{}, kPeriod, {0.3, -0.1});
  for (const BodyVelocity u : {BodyVelocity{1.0, 0.5}, {-0.7, 1.5}, {0.1 + 1e-17, 0.3}}) {
    const BodyVelocity out = limiter.limit(u);
    EXPECT_EQ(out.v, u.v);
    EXPECT_EQ(out.w, u.w);
  }
}

TEST(RateLimiter, AccelerationLimitRampsAStep) {
  // A step from 0 to 1 m/s under a_max = 0.5 m/s^2: each period adds a_max h = 0.05 m/s,
  // so the command reaches 1 m/s after 20 periods and stays. w is unlimited.
  CommandRateLimits limits;
  limits.v_acceleration = 0.5;
  RateLimiter limiter(limits, kPeriod, {0.0, 0.0});
  for (int k = 1; k <= 25; ++k) {
    const BodyVelocity out = limiter.limit({1.0, 0.7});
    EXPECT_NEAR(out.v, std::min(1.0, 0.05 * k), 1e-12) << k;
    EXPECT_EQ(out.w, 0.7);
  }
}

TEST(RateLimiter, JerkLimitRampsTheAcceleration) {
  // From rest towards a far target under j_max = 2 m/s^3 and a_max = 1 m/s^2: the
  // acceleration grows by j h = 0.2 m/s^2 a period, a_k = 0.2 k until a_max (k = 5), so
  // v_k = h sum a_i = 0.1 * 0.2 k (k + 1) / 2 = 0.01 k (k + 1) for k <= 5, then + 0.1 a period.
  CommandRateLimits limits;
  limits.v_acceleration = 1.0;
  limits.v_jerk = 2.0;
  RateLimiter limiter(limits, kPeriod, {0.0, 0.0});
  double v = 0.0;
  for (int k = 1; k <= 10; ++k) {
    v = limiter.limit({10.0, 0.0}).v;
    const double expected = k <= 5 ? 0.01 * k * (k + 1) : 0.3 + 0.1 * (k - 5);
    EXPECT_NEAR(v, expected, 1e-12) << k;
  }
}

TEST(RateLimiter, StartsFromTheGivenVelocity) {
  // Already at 0.5 m/s with a_max = 0.5: holding 0.5 needs no acceleration, so it passes;
  // a drop to 0 is ramped by 0.05 m/s a period.
  CommandRateLimits limits;
  limits.v_acceleration = 0.5;
  RateLimiter limiter(limits, kPeriod, {0.5, 0.0});
  EXPECT_NEAR(limiter.limit({0.5, 0.0}).v, 0.5, 1e-12);
  EXPECT_NEAR(limiter.limit({0.0, 0.0}).v, 0.45, 1e-12);
}

}  // namespace
}  // namespace wmr
