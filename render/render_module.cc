// The entry point of the render module, wmrsim-render.so (render/frame_recording.h):
// the only symbol the module exports; everything else it holds is linked in privately.
#include "render/frame_recorder.h"
#include "render/frame_recording.h"

extern "C" __attribute__((visibility("default"))) wmr::FrameRecording* wmrsim_make_frame_recording(
    unsigned long abi, const wmr::Scenario& scenario, const std::filesystem::path& out,
    wmr::FrameOutputs outputs) {
  if (abi != wmr::kRenderModuleAbi) return nullptr;
  return new wmr::FrameRecorder(scenario, out, outputs);
}
