#include "tools/cli/run_with_frames.h"

#include <future>
#include <memory>
#include <vector>

#include "tools/cli/async_frame_recording.h"
#include "tools/cli/render_module.h"

namespace wmr {

RunOutcome execute_run_with_frames(const Scenario& scenario, const std::filesystem::path& out,
                                   FrameOutputs outputs, const std::atomic<bool>* stop) {
  std::unique_ptr<FrameRecording> recorder;
  std::vector<RunObserver*> observers;
  if (outputs.frames || outputs.video) {
    // The render module loads while the run begins.
    recorder = std::make_unique<AsyncFrameRecording>(std::async(
        std::launch::async, [&] { return make_frame_recording(scenario, out, outputs); }));
    observers.push_back(recorder.get());
  }
  RunOutcome outcome = execute_run(scenario, out, observers, stop);
  if (recorder) recorder->finish();
  return outcome;
}

}  // namespace wmr
