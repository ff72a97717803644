#include "tools/cli/render_module.h"

#include <dlfcn.h>

#include <optional>
#include <string>

#include "sim/io/input_error.h"
#include "tools/cli/executable_directory.h"

namespace wmr {
namespace {

constexpr char kRenderModuleName[] = "wmrsim-render.so";

[[noreturn]] void throw_unloadable(const std::filesystem::path& module, const std::string& why) {
  throw InputError("--frames/--video: cannot load the render module " + module.string() + " (" +
                   why + "); it is built and installed next to the wmrsim executable");
}

MakeFrameRecording load_entry_point() {
  const std::filesystem::path module = render_module_path();
  // RTLD_LOCAL: the module's copies of wmrsim's code stay its own. Never closed: its
  // libraries (llvmpipe, x264) keep threads and state until the process exits.
  void* handle = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* error = dlerror();
    throw_unloadable(module, error != nullptr ? error : "dlopen failed");
  }
  void* entry = dlsym(handle, kMakeFrameRecordingSymbol);
  if (entry == nullptr) throw_unloadable(module, std::string("no ") + kMakeFrameRecordingSymbol);
  return reinterpret_cast<MakeFrameRecording>(entry);
}

}  // namespace

std::filesystem::path render_module_path() {
  const std::optional<std::filesystem::path> folder = executable_directory();
  if (!folder) return kRenderModuleName;  // no /proc: the name alone, so that dlopen names it
  return *folder / kRenderModuleName;
}

std::unique_ptr<FrameRecording> make_frame_recording(const Scenario& scenario,
                                                     const std::filesystem::path& out,
                                                     FrameOutputs outputs) {
  static const MakeFrameRecording make = load_entry_point();
  std::unique_ptr<FrameRecording> recording(make(kRenderModuleAbi, scenario, out, outputs));
  if (!recording) {
    throw_unloadable(render_module_path(), "it was built from other sources than this wmrsim");
  }
  return recording;
}

}  // namespace wmr
