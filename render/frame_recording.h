#pragma once

#include <filesystem>

#include "sim/run/step_record.h"
#include "sim/scenario/scenario.h"

namespace wmr {

/// What a run renders.
struct FrameOutputs {
  bool frames{false};  // OUT/frames/000000.png, 000001.png, ...
  bool video{false};   // OUT/video.mp4
};

/// A run's frames and video as the command line sees them: a RunObserver to pass to
/// execute_run() and a finish() to call after it (render/run_renderer.h implements it).
///
/// This is the whole interface between `wmrsim` and the render module
/// (`wmrsim-render.so`, render_module.cc), which is loaded only when a run asks for
/// frames or video, so that a headless run maps none of OSMesa, FFmpeg, libpng or
/// FreeType. Both sides are built from the same sources in the same build; the
/// module refuses a caller whose kRenderModuleAbi differs.
class FrameRecording : public RunObserver {
 public:
  /// Waits for every queued frame, finishes the video and renames it into place.
  /// Rethrows a failure of the rendering (RenderError, OutputError). Call once.
  virtual void finish() = 0;
};

/// Changes whenever a type that crosses the module boundary changes size.
inline constexpr unsigned long kRenderModuleAbi =
    (1ul << 48) + (sizeof(Scenario) << 24) + (sizeof(StepRecord) << 8) + sizeof(FrameOutputs);

/// The module's entry point, looked up by kMakeFrameRecordingSymbol: a new recording of
/// `scenario` into `out` (the caller owns and deletes it), or nullptr with `abi` not
/// the module's. Throws what the RunRenderer constructor throws.
using MakeFrameRecording = FrameRecording* (*)(unsigned long abi, const Scenario& scenario,
                                               const std::filesystem::path& out,
                                               FrameOutputs outputs);
inline constexpr char kMakeFrameRecordingSymbol[] = "wmrsim_make_frame_recording";

}  // namespace wmr
