// The entry point of the render module, wmrsim-render.so (render/frame_recording.h):
// the only symbol the module exports; everything else it holds is linked in privately.
#include <malloc.h>

#include "render/frame_recording.h"
#include "render/run_renderer.h"

extern "C" __attribute__((visibility("default"))) wmr::FrameRecording* wmrsim_make_frame_recording(
    unsigned long abi, const wmr::Scenario& scenario, const std::filesystem::path& out,
    wmr::FrameOutputs outputs) {
  if (abi != wmr::kRenderModuleAbi) return nullptr;
  // Large blocks stay in the heap once freed (glibc would hand them back and fault them
  // in again): assimp's OBJ reader takes and frees a 16 MB buffer per mesh file, 4,096
  // page faults each. A frames run only.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  return new wmr::RunRenderer(scenario, out, outputs);
}
