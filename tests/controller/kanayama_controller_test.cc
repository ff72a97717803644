// Tests Kanayama's law against its closed form v = v_r cos e_th + kx e_x,
// w = w_r + v_r (ky e_y + kth sin e_th) at hand-picked errors, and that it reports no
// sliding surfaces.
#include "controller/kanayama_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmr {
namespace {

// A few products and sums of O(1) numbers: a few ulps.
constexpr double kTight = 1e-14;

ReferenceSample reference_at(const Pose2& pose, double u_r, double w_r) {
  ReferenceSample ref;
  ref.pose = pose;
  ref.u_r = u_r;
  ref.w_r = w_r;
  return ref;
}

TEST(KanayamaController, NameIsKanayama) { EXPECT_EQ(KanayamaController({}).name(), "kanayama"); }

TEST(KanayamaController, OnTheReferenceItCommandsTheReference) {
  // e = 0: v = v_r cos 0 + 0 = v_r, w = w_r + v_r (0 + sin 0) = w_r.
  const Pose2 pose{2.0, -1.0, 2.5};
  KanayamaController controller({3.0, 4.0, 5.0});
  const ControllerOutput out = controller.update(reference_at(pose, 0.7, -0.3), pose);
  EXPECT_NEAR(out.command.v, 0.7, kTight);
  EXPECT_NEAR(out.command.w, -0.3, kTight);
}

TEST(KanayamaController, MatchesTheClosedFormAtAHandPickedError) {
  // Robot at the origin heading 0, so the errors are the reference pose itself:
  // e_x = 0.3, e_y = -0.2, e_th = pi/6. With v_r = 1.2, w_r = 0.4, kx = 2, ky = 5,
  // kth = 3:
  //   v = 1.2 cos(pi/6) + 2 * 0.3 = 0.6 sqrt(3) + 0.6 = 1.6392304845...,
  //   w = 0.4 + 1.2 (5 * -0.2 + 3 * 0.5) = 0.4 + 1.2 * 0.5 = 1.0.
  KanayamaController controller({2.0, 5.0, 3.0});
  const ControllerOutput out =
      controller.update(reference_at({0.3, -0.2, std::numbers::pi / 6}, 1.2, 0.4), {0, 0, 0});
  EXPECT_NEAR(out.command.v, 0.6 * std::sqrt(3.0) + 0.6, kTight);
  EXPECT_NEAR(out.command.w, 1.0, kTight);
  EXPECT_EQ(out.s1, 0.0);
  EXPECT_EQ(out.s2, 0.0);
  EXPECT_FALSE(out.denominator_guarded);
}

TEST(KanayamaController, ErrorIsTakenInTheRobotFrame) {
  // Robot at (1, 1) heading pi/2 (along world +y), gains kx = 2, ky = 5, kth = 3,
  // v_r = 1, w_r = 0.4, reference heading pi/2 too (e_th = 0):
  //  - reference 0.5 m further along +y is 0.5 m ahead: e_x = 0.5, e_y = 0, so
  //    v = 1 + 2 * 0.5 = 2, w = 0.4;
  //  - reference at (0.5, 1), 0.5 m along -x, is 0.5 m to the robot's left: e_x = 0,
  //    e_y = 0.5, so v = 1, w = 0.4 + 1 * 5 * 0.5 = 2.9.
  const double half_pi = std::numbers::pi / 2;
  const Pose2 robot{1.0, 1.0, half_pi};
  KanayamaController controller({2.0, 5.0, 3.0});
  const ControllerOutput ahead =
      controller.update(reference_at({1.0, 1.5, half_pi}, 1.0, 0.4), robot);
  EXPECT_NEAR(ahead.command.v, 2.0, kTight);
  EXPECT_NEAR(ahead.command.w, 0.4, kTight);
  const ControllerOutput left =
      controller.update(reference_at({0.5, 1.0, half_pi}, 1.0, 0.4), robot);
  EXPECT_NEAR(left.command.v, 1.0, kTight);
  EXPECT_NEAR(left.command.w, 2.9, kTight);
}

TEST(KanayamaController, HeadingErrorEntersThroughItsSineAndCosine) {
  // Same position, reference heading pi/2 ahead of the robot's: e_x = e_y = 0,
  // e_th = pi/2, so v = v_r cos(pi/2) = 0 (to rounding, 6e-17 v_r) and
  // w = w_r + v_r kth sin(pi/2) = 0.4 + 1.5 * 3 = 4.9. Half a turn the other way
  // (e_th = -pi/2) gives w = 0.4 - 4.5 = -4.1.
  KanayamaController controller({2.0, 5.0, 3.0});
  const Pose2 robot{0.0, 0.0, 0.0};
  const double half_pi = std::numbers::pi / 2;
  const ControllerOutput left = controller.update(reference_at({0, 0, half_pi}, 1.5, 0.4), robot);
  EXPECT_NEAR(left.command.v, 0.0, kTight);
  EXPECT_NEAR(left.command.w, 4.9, kTight);
  const ControllerOutput right = controller.update(reference_at({0, 0, -half_pi}, 1.5, 0.4), robot);
  EXPECT_NEAR(right.command.v, 0.0, kTight);
  EXPECT_NEAR(right.command.w, -4.1, kTight);
}

}  // namespace
}  // namespace wmr
