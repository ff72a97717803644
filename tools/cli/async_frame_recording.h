#pragma once

#include <cstddef>
#include <deque>
#include <future>
#include <memory>
#include <utility>

#include "render/frame_recording.h"
#include "sim/plant/plant.h"

namespace wmr {

/// A FrameRecording still being made on another thread (loading the render module maps
/// OSMesa, LLVM and FFmpeg: about 0.2 s), so that the run begins meanwhile. Until it is
/// there, each record is kept with a copy of its plant state, up to kMaxHeldRecords
/// (about 8 MB); then the run waits for it, as its final record always does. The held
/// records reach it in order, then every later one as it comes. What making it throws
/// (InputError: no module; RenderError) is rethrown by the on_step() that first needs
/// it, at the latest the run's final one: before the run writes its outputs.
class AsyncFrameRecording final : public FrameRecording {
 public:
  static constexpr std::size_t kMaxHeldRecords = 16384;

  explicit AsyncFrameRecording(std::future<std::unique_ptr<FrameRecording>> making);
  /// Waits for the recording being made, then drops it (its destructor stops its threads).
  ~AsyncFrameRecording() override;

  void on_step(const StepRecord& record) override;
  void finish() override;

 private:
  FrameRecording& made();  // waits; forwards what was held

  std::future<std::unique_ptr<FrameRecording>> making_;
  std::unique_ptr<FrameRecording> recording_;
  std::deque<std::pair<StepRecord, PlantState>> held_;
};

}  // namespace wmr
