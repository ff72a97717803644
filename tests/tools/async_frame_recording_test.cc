// Tests tools/cli/async_frame_recording.h: records that come while the recording is being
// made reach it later, in order, each with its own plant state and reference; a failure
// to make it stops the run at the next record; memory held is bounded.
#include "tools/cli/async_frame_recording.h"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>
#include <vector>

#include "controller/reference_trajectory.h"
#include "sim/io/input_error.h"
#include "sim/plant/plant.h"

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

/// A pending recording fed with records of a run along LineAlongX; `make()` hands it the
/// recording that collects what reaches it.
class AsyncFrameRecordingTest : public ::testing::Test {
 protected:
  void make() { made_.set_value(std::make_unique<SeeingRecording>(&seen_, &finished_)); }
  void fail() { made_.set_exception(std::make_exception_ptr(InputError("no render module"))); }
  /// One record of step k at t with the plant's x at `plant_x`.
  void step(long k, double t, double plant_x = 0.0, bool final = false) {
    record_.reset_to(k, t, trajectory_.get());
    record_.final = final;
    plant_.pose.x = plant_x;
    record_.plant = &plant_;
    pending_.on_step(record_);
  }

  std::vector<Seen> seen_;
  bool finished_ = false;
  std::promise<std::unique_ptr<FrameRecording>> made_;
  AsyncFrameRecording pending_{made_.get_future()};
  // The run's plant state and trajectory live only as long as the run: the pending
  // recording must keep its own copies of what it holds.
  std::unique_ptr<LineAlongX> trajectory_ = std::make_unique<LineAlongX>();
  PlantState plant_;
  StepRecord record_;
};

TEST_F(AsyncFrameRecordingTest, RecordsHeldWhileItIsMadeArriveInOrderWithTheirOwnState) {
  for (long k = 0; k < 5; ++k) {
    step(k, 0.1 * static_cast<double>(k), 10.0 + static_cast<double>(k));
  }
  EXPECT_TRUE(seen_.empty());  // nothing to forward to yet
  make();
  step(5, 0.5, 15.0);  // the held five first, then this one
  trajectory_.reset();
  pending_.finish();
  ASSERT_EQ(seen_.size(), 6u);
  for (std::size_t i = 0; i < seen_.size(); ++i) {
    EXPECT_EQ(seen_[i].step, static_cast<long>(i));
    EXPECT_DOUBLE_EQ(seen_[i].t, 0.1 * static_cast<double>(i));
    EXPECT_DOUBLE_EQ(seen_[i].plant_x, 10.0 + static_cast<double>(i));
    EXPECT_DOUBLE_EQ(seen_[i].reference_x, 0.1 * static_cast<double>(i));  // x_ref(t) = t
  }
  EXPECT_TRUE(finished_);
}

TEST_F(AsyncFrameRecordingTest, HeldRecordsReachARecordingMadeOnlyAtFinish) {
  // A run shorter than the module's load: every record is held, and finish() hands
  // them over after the run's trajectory is gone.
  step(3, 0.3);
  trajectory_.reset();
  make();
  pending_.finish();
  ASSERT_EQ(seen_.size(), 1u);
  EXPECT_DOUBLE_EQ(seen_[0].reference_x, 0.3);
  EXPECT_TRUE(finished_);
}

TEST_F(AsyncFrameRecordingTest, AFailureToMakeItIsRethrownByTheStepThatNeedsIt) {
  step(0, 0.0);  // held
  fail();
  EXPECT_THROW(step(1, 0.001), InputError);
}

TEST_F(AsyncFrameRecordingTest, TheFinalRecordWaitsForAFailureToMakeIt) {
  // A run shorter than a failing module load must still fail before it commits its
  // log: its final record (which execute_run sees through before committing) waits.
  step(0, 0.0);  // held
  std::thread maker([this] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    fail();
  });
  EXPECT_THROW(step(1, 0.001, 0.0, /*final=*/true), InputError);
  maker.join();
}

TEST_F(AsyncFrameRecordingTest, HoldsAtMostItsLimitThenWaitsForTheRecording) {
  const auto limit = static_cast<long>(AsyncFrameRecording::kMaxHeldRecords);
  for (long k = 0; k < limit; ++k) step(k, 0.0);
  // The next record waits for the recording: made on another thread, it then receives
  // every held record and this one.
  std::thread maker([this] { make(); });
  step(limit, 0.0);
  maker.join();
  EXPECT_EQ(seen_.size(), static_cast<std::size_t>(limit) + 1);
  EXPECT_EQ(seen_.back().step, limit);
}

}  // namespace
}  // namespace wmr
