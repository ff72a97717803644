// libFuzzer target: the sweep loader must turn any bytes into a Sweep or an InputError,
// never a crash, hang or other exception. Each distinct override is validated once
// (SweepLoadOptions::validate_every_run off): a 1e5-run grid costs its distinct values,
// so the fuzzer spends its time on new inputs rather than on repeating one. The robots
// are loaded and their files digested once per process (one cache for every input).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "sim/io/input_error.h"
#include "sim/robot/robot_model_cache.h"
#include "sim/scenario/sweep_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Anchored in scenarios/sweeps/ so that the seed corpus's base paths resolve.
  static const std::filesystem::path file =
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios/sweeps/fuzzed.yaml";
  static const auto robots = std::make_shared<wmr::RobotModelCache>();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    wmr::parse_sweep(text, file,
                     wmr::SweepLoadOptions{.validate_every_run = false, .robot_cache = robots});
  } catch (const wmr::InputError&) {
    // The expected outcome for broken input.
  }
  return 0;
}
