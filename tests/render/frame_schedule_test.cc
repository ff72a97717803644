// Tests render/frame_schedule.h: how many frames a run gets and which step each shows.
#include "render/frame_schedule.h"

#include <gtest/gtest.h>

namespace wmr {
namespace {

TEST(FrameScheduleTest, FramesCoverTheRunWithoutItsEndTime) {
  EXPECT_EQ(frame_count(3.0, 30.0), 90);  // t = 0 ... 89/30 s
  EXPECT_EQ(frame_count(20.0, 30.0), 600);
  EXPECT_EQ(frame_count(0.1, 30.0), 3);    // 3.0000000000000004 frames: rounding noise, 3
  EXPECT_EQ(frame_count(3.01, 30.0), 91);  // 90.3: a partial interval still starts a frame
  EXPECT_EQ(frame_count(1.0, 29.97), 30);
}

TEST(FrameScheduleTest, EachFrameShowsTheNearestPhysicsStep) {
  // dt = 1 ms, 30 fps: frame 1 at 33.3 ms -> step 33, frame 2 at 66.7 ms -> step 67.
  EXPECT_EQ(frame_step(0, 30.0, 0.001), 0);
  EXPECT_EQ(frame_step(1, 30.0, 0.001), 33);
  EXPECT_EQ(frame_step(2, 30.0, 0.001), 67);
  EXPECT_EQ(frame_step(89, 30.0, 0.001), 2967);
  EXPECT_DOUBLE_EQ(frame_time(45, 30.0), 1.5);
}

}  // namespace
}  // namespace wmr
