// Tests render/camera.h: the follow camera sits where it always has for the paper robot
// (scale 1), and at scale s it is the same view of the world scaled by s about the robot.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <numbers>

namespace wmr {
namespace {

Eigen::Vector3d eye_of(const CameraView& camera) { return camera.view.inverse().block<3, 1>(0, 3); }

TEST(FollowCameraTest, AtScaleOneSits2_4mBehind1_2mRightAnd1_6mUp) {
  // Heading +y: behind is -y, right is +x.
  const Pose2 robot{1.0, 2.0, std::numbers::pi / 2};
  const CameraView camera = follow_camera(robot, 4.0 / 3.0);
  EXPECT_TRUE(eye_of(camera).isApprox(Eigen::Vector3d(1.0 + 1.2, 2.0 - 2.4, 1.6), 1e-12))
      << eye_of(camera).transpose();
  EXPECT_TRUE(eye_of(follow_camera(robot, 4.0 / 3.0, 1.0)).isApprox(eye_of(camera), 1e-15));
  // It looks at 0.8 m ahead, 0.1 m up: the image centre.
  const Eigen::Vector2d centre = camera.project({1.0, 2.8, 0.1}, 640, 480);
  EXPECT_NEAR(centre.x(), 320.0, 1e-9);
  EXPECT_NEAR(centre.y(), 240.0, 1e-9);
}

TEST(FollowCameraTest, AtScaleSItSeesTheWorldScaledBySAboutTheRobotAsAtScaleOne) {
  const Pose2 robot{-0.5, 0.3, 0.7};
  const Eigen::Vector3d centre(robot.x, robot.y, 0.0);
  const double s = 0.2 / 0.7;
  const CameraView paper = follow_camera(robot, 4.0 / 3.0);
  const CameraView scaled = follow_camera(robot, 4.0 / 3.0, s);
  EXPECT_TRUE(eye_of(scaled).isApprox(centre + s * (eye_of(paper) - centre), 1e-12));
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, 0.2, 0.0), Eigen::Vector3d(-0.7, 0.4, 0.3),
                                   Eigen::Vector3d(0.4, 0.9, 0.2)}) {
    const Eigen::Vector2d a = paper.project(p, 640, 480);
    const Eigen::Vector2d b = scaled.project(centre + s * (p - centre), 640, 480);
    EXPECT_NEAR(a.x(), b.x(), 1e-6);
    EXPECT_NEAR(a.y(), b.y(), 1e-6);
  }
}

}  // namespace
}  // namespace wmr
