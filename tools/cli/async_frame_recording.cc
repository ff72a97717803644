#include "tools/cli/async_frame_recording.h"

#include <chrono>

namespace wmr {

AsyncFrameRecording::AsyncFrameRecording(std::future<std::unique_ptr<FrameRecording>> making)
    : making_(std::move(making)) {}

AsyncFrameRecording::~AsyncFrameRecording() {
  if (making_.valid()) making_.wait();
}

void AsyncFrameRecording::on_step(const StepRecord& record) {
  // The final record waits for the recording: a failure to make it must stop the run
  // before the run commits its outputs.
  if (!recording_ && !record.final && held_.size() < kMaxHeldRecords &&
      making_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    // Computed now, while the run's trajectory exists: the copy keeps what was computed,
    // so a held record stays valid even for a caller that reaches finish() without a
    // final record (a run's final record hands everything over while the run lives).
    static_cast<void>(record.reference());
    static_cast<void>(record.error());
    held_.emplace_back(record, *record.plant);
    return;
  }
  made().on_step(record);
}

void AsyncFrameRecording::finish() { made().finish(); }

FrameRecording& AsyncFrameRecording::made() {
  if (!recording_) {
    recording_ = making_.get();
    for (auto& [record, plant] : held_) {
      record.plant = &plant;
      recording_->on_step(record);
    }
    held_.clear();
  }
  return *recording_;
}

}  // namespace wmr
