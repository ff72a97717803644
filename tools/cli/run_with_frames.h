#pragma once

#include <atomic>
#include <filesystem>

#include "render/frame_recording.h"
#include "sim/execution/run_execution.h"

namespace wmr {

/// execute_run() with the render module's recording (tools/cli/render_module.h) watching when
/// `outputs` asks for frames or a video (written into `out` beside log.csv), finished after
/// the run: what `run` and `check` do for --frames and --video. Throws what execute_run
/// and make_frame_recording throw (InputError for a missing module, RenderError when the
/// robot's meshes or the GL context cannot be had).
RunOutcome execute_run_with_frames(const Scenario& scenario, const std::filesystem::path& out,
                                   FrameOutputs outputs, const std::atomic<bool>* stop);

}  // namespace wmr
