// libFuzzer target: the scenario loader must turn any bytes into a Scenario or an
// InputError, never a crash, hang or other exception. Robots load through one cache for
// the whole process (the URDF builder has a fuzzer of its own), so that the time goes to
// the scenario's keys.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "sim/io/input_error.h"
#include "sim/robot/robot_model_cache.h"
#include "sim/scenario/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Anchored in scenarios/ so that the seed corpus's robot paths resolve.
  static const std::filesystem::path file =
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios/fuzzed.yaml";
  static wmr::RobotModelCache robots;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    wmr::parse_scenario(text, file, wmr::ScenarioLoadOptions{.robot_cache = &robots});
  } catch (const wmr::InputError&) {
    // The expected outcome for broken input.
  }
  return 0;
}
