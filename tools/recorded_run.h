#pragma once

#include <atomic>
#include <filesystem>

#include "render/frame_recorder.h"
#include "sim/execution/run_execution.h"

namespace wmr {

/// execute_run() with a FrameRecorder watching when `outputs` asks for frames or a video
/// (written into `out` beside log.csv), finished after the run: what `run` and `check`
/// do for --frames and --video. Throws what execute_run and FrameRecorder throw
/// (RenderError when the robot's meshes or the GL context cannot be had).
RunOutcome execute_recorded_run(const Scenario& scenario, const std::filesystem::path& out,
                                FrameOutputs outputs, const std::atomic<bool>* stop);

}  // namespace wmr
