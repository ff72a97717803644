// Tests tools/pending_frame_recording.h: records that come while the recording is being
// made reach it later, in order, each with its own plant state and reference; a failure
// to make it stops the run at the next record; memory held is bounded.
#include "tools/pending_frame_recording.h"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>
#include <vector>

#include "controller/reference_trajectory.h"
#include "sim/io/input_error.h"

namespace wmr {
namespace {

/// What reached the recording: each record's step, time, x of its plant, and the x of
/// its reference.
struct Seen {
  long step;
  double t;
  double plant_x;
  double reference_x;
};

class SeeingRecording final : public FrameRecording {
 public:
  explicit SeeingRecording(std::vector<Seen>* seen, bool* finished)
      : seen_(seen), finished_(finished) {}
  void on_step(const StepRecord& r) override {
    seen_->push_back({r.step, r.t, r.plant->pose.x, r.reference().pose.x});
  }
  void finish() override { *finished_ = true; }

 private:
  std::vector<Seen>* seen_;
  bool* finished_;
};

/// x = t: a straight line at 1 m/s along x (the reference's x at t is t).
class LineAlongX final : public ReferenceTrajectory {
 public:
  PathDerivatives path_at(double t) const override {
    PathDerivatives p;
    p.position = Eigen::Vector2d(t, 0.0);
    p.velocity = Eigen::Vector2d(1.0, 0.0);
    return p;
  }
};

TEST(PendingFrameRecording, RecordsHeldWhileItIsMadeArriveInOrderWithTheirOwnState) {
  std::vector<Seen> seen;
  bool finished = false;
  std::promise<std::unique_ptr<FrameRecording>> made;
  std::vector<Seen> expected;
  {
    PendingFrameRecording pending(made.get_future());
    // The run's plant state and trajectory live only as long as the run: the pending
    // recording must keep its own copies of what it holds.
    auto trajectory = std::make_unique<LineAlongX>();
    PlantState plant;
    StepRecord record;
    for (long k = 0; k < 5; ++k) {
      record.reset_to(k, 0.1 * static_cast<double>(k), trajectory.get());
      plant.pose.x = 10.0 + static_cast<double>(k);
      record.plant = &plant;
      pending.on_step(record);
      expected.push_back({k, 0.1 * k, 10.0 + k, 0.1 * k});
    }
    EXPECT_TRUE(seen.empty());  // nothing to forward to yet
    made.set_value(std::make_unique<SeeingRecording>(&seen, &finished));
    record.reset_to(5, 0.5, trajectory.get());
    plant.pose.x = 15.0;
    pending.on_step(record);  // the held five first, then this one
    expected.push_back({5, 0.5, 15.0, 0.5});
    trajectory.reset();
    pending.finish();
  }
  ASSERT_EQ(seen.size(), expected.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].step, expected[i].step);
    EXPECT_DOUBLE_EQ(seen[i].t, expected[i].t);
    EXPECT_DOUBLE_EQ(seen[i].plant_x, expected[i].plant_x);
    EXPECT_DOUBLE_EQ(seen[i].reference_x, expected[i].reference_x);
  }
  EXPECT_TRUE(finished);
}

TEST(PendingFrameRecording, HeldRecordsReachARecordingMadeOnlyAtFinish) {
  // A run shorter than the module's load: every record is held, and finish() hands
  // them over after the run's trajectory is gone.
  std::vector<Seen> seen;
  bool finished = false;
  std::promise<std::unique_ptr<FrameRecording>> made;
  PendingFrameRecording pending(made.get_future());
  {
    LineAlongX trajectory;
    PlantState plant;
    StepRecord record;
    record.reset_to(3, 0.3, &trajectory);
    record.plant = &plant;
    pending.on_step(record);
  }
  made.set_value(std::make_unique<SeeingRecording>(&seen, &finished));
  pending.finish();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_DOUBLE_EQ(seen[0].reference_x, 0.3);
  EXPECT_TRUE(finished);
}

TEST(PendingFrameRecording, AFailureToMakeItIsRethrownByTheStepThatNeedsIt) {
  std::promise<std::unique_ptr<FrameRecording>> made;
  PendingFrameRecording pending(made.get_future());
  LineAlongX trajectory;
  PlantState plant;
  StepRecord record;
  record.reset_to(0, 0.0, &trajectory);
  record.plant = &plant;
  pending.on_step(record);  // held
  made.set_exception(std::make_exception_ptr(InputError("no render module")));
  EXPECT_THROW(pending.on_step(record), InputError);
}

TEST(PendingFrameRecording, TheFinalRecordWaitsForAFailureToMakeIt) {
  // A run shorter than a failing module load must still fail before it commits its
  // log: its final record (which execute_run sees through before committing) waits.
  std::promise<std::unique_ptr<FrameRecording>> made;
  PendingFrameRecording pending(made.get_future());
  LineAlongX trajectory;
  PlantState plant;
  StepRecord record;
  record.reset_to(0, 0.0, &trajectory);
  record.plant = &plant;
  pending.on_step(record);  // held
  std::thread maker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    made.set_exception(std::make_exception_ptr(InputError("no render module")));
  });
  record.reset_to(1, 0.001, &trajectory);
  record.final = true;
  EXPECT_THROW(pending.on_step(record), InputError);
  maker.join();
}

TEST(PendingFrameRecording, HoldsAtMostItsLimitThenWaitsForTheRecording) {
  std::vector<Seen> seen;
  bool finished = false;
  std::promise<std::unique_ptr<FrameRecording>> made;
  PendingFrameRecording pending(made.get_future());
  LineAlongX trajectory;
  PlantState plant;
  StepRecord record;
  record.plant = &plant;
  for (std::size_t k = 0; k < PendingFrameRecording::kMaxHeldRecords; ++k) {
    record.reset_to(static_cast<long>(k), 0.0, &trajectory);
    pending.on_step(record);
  }
  // The next record waits for the recording: made on another thread, it then receives
  // every held record and this one.
  std::thread maker([&] { made.set_value(std::make_unique<SeeingRecording>(&seen, &finished)); });
  record.reset_to(static_cast<long>(PendingFrameRecording::kMaxHeldRecords), 0.0, &trajectory);
  pending.on_step(record);
  maker.join();
  EXPECT_EQ(seen.size(), PendingFrameRecording::kMaxHeldRecords + 1);
  EXPECT_EQ(seen.back().step, static_cast<long>(PendingFrameRecording::kMaxHeldRecords));
}

}  // namespace
}  // namespace wmr
