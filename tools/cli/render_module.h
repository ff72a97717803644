#pragma once

#include <filesystem>
#include <memory>

#include "render/frame_recording.h"

namespace wmr {

/// Where `wmrsim` looks for its render module: `wmrsim-render.so` in the folder of the
/// running executable (/proc/self/exe), in the build tree and where `cmake --install`
/// puts both (bin/).
std::filesystem::path render_module_path();

/// A recording of `scenario`'s frames and/or video into `out`, made by the render
/// module, which is loaded (dlopen) on the first call and stays loaded: headless runs
/// never map OSMesa, FFmpeg, libpng or FreeType. Throws InputError (exit code 2) naming
/// the module when it is missing, cannot be loaded or belongs to another build; throws
/// what the module's RunRenderer throws (RenderError, OutputError).
std::unique_ptr<FrameRecording> make_frame_recording(const Scenario& scenario,
                                                     const std::filesystem::path& out,
                                                     FrameOutputs outputs);

}  // namespace wmr
