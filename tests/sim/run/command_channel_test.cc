// Tests the command channel: delays in whole physics steps, seeded losses that hold the
// last command, and arrival in the order sent.
#include "sim/run/command_channel.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace wmr {
namespace {

TEST(CommandChannel, WithoutDelayACommandArrivesInTheStepItIsSent) {
  CommandChannel channel({0.0, 0.0}, 0.001, 1);
  EXPECT_TRUE(channel.send(7, {1.0, 2.0}));
  const auto arrived = channel.receive(7);
  ASSERT_TRUE(arrived);
  EXPECT_EQ(arrived->left, 1.0);
  EXPECT_EQ(arrived->right, 2.0);
  EXPECT_FALSE(channel.receive(8));  // nothing new: the drivers hold it
}

TEST(CommandChannel, ADelayOf50MsAtOneKilohertzIsFiftySteps) {
  CommandChannel channel({0.05, 0.0}, 0.001, 1);
  EXPECT_EQ(channel.delay_steps(), 50);
  channel.send(100, {3.0, 4.0});
  for (long step = 100; step < 150; ++step) EXPECT_FALSE(channel.receive(step)) << step;
  const auto arrived = channel.receive(150);
  ASSERT_TRUE(arrived);
  EXPECT_EQ(arrived->left, 3.0);
}

TEST(CommandChannel, CommandsInFlightArriveInOrder) {
  // Period 10 steps, delay 25 steps: three commands are in flight at once.
  CommandChannel channel({0.025, 0.0}, 0.001, 1);
  for (long k = 0; k < 5; ++k) channel.send(10 * k, {static_cast<double>(k), 0.0});
  for (long k = 0; k < 5; ++k) {
    const auto arrived = channel.receive(10 * k + 25);
    ASSERT_TRUE(arrived) << k;
    EXPECT_EQ(arrived->left, static_cast<double>(k));
  }
}

TEST(CommandChannel, LossesFollowTheirProbabilityAndTheSeed) {
  // 20000 draws at p = 0.1: the count of losses is binomial, mean 2000, sd
  // sqrt(20000 * 0.1 * 0.9) = 42.4; 5 sd is 212.
  CommandChannel channel({0.0, 0.1}, 0.001, 42);
  for (long k = 0; k < 20000; ++k) channel.send(k, {0.0, 0.0});
  EXPECT_NEAR(static_cast<double>(channel.dropped()), 2000.0, 212.0);
  // The same seed loses the same commands; another seed others.
  CommandChannel same({0.0, 0.1}, 0.001, 42), other({0.0, 0.1}, 0.001, 43);
  int differences = 0;
  CommandChannel replay({0.0, 0.1}, 0.001, 42);
  for (long k = 0; k < 1000; ++k) {
    const bool a = same.send(k, {0.0, 0.0});
    EXPECT_EQ(a, replay.send(k, {0.0, 0.0}));
    differences += a != other.send(k, {0.0, 0.0});
  }
  EXPECT_GT(differences, 50);  // two independent p = 0.1 streams differ in ~18 % of draws
}

TEST(CommandChannel, ALostCommandLeavesTheLastOneInForce) {
  // p = 0.5: find a loss and check that the step it was due brings nothing.
  CommandChannel channel({0.0, 0.5}, 0.001, 3);
  bool saw_loss = false;
  for (long k = 0; k < 64 && !saw_loss; ++k) {
    const bool sent = channel.send(k, {static_cast<double>(k), 0.0});
    const auto arrived = channel.receive(k);
    EXPECT_EQ(arrived.has_value(), sent);
    saw_loss = !sent;
  }
  EXPECT_TRUE(saw_loss);
}

TEST(CommandChannel, RejectsAnImpossibleLink) {
  EXPECT_THROW(CommandChannel({-0.1, 0.0}, 0.001, 1), std::invalid_argument);
  EXPECT_THROW(CommandChannel({0.0, 1.0}, 0.001, 1), std::invalid_argument);
}

}  // namespace
}  // namespace wmr
