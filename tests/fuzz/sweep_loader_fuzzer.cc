// libFuzzer target: the sweep loader (which builds and validates every run's scenario)
// must turn any bytes into a Sweep or an InputError, never a crash, hang or other
// exception.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "sim/io/input_error.h"
#include "sim/scenario/sweep_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Anchored in scenarios/sweeps/ so that the seed corpus's base paths resolve.
  static const std::filesystem::path file =
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios/sweeps/fuzzed.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    wmr::parse_sweep(text, file);
  } catch (const wmr::InputError&) {
    // The expected outcome for broken input.
  }
  return 0;
}
