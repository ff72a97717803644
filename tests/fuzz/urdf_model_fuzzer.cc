// libFuzzer target: URDF text to RobotModel (urdfdom, tinyxml2 and our validation)
// must give a model or an InputError, never a crash, hang or other exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/io/input_error.h"
#include "sim/robot/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    wmr::parse_robot_model(xml, "fuzzed.urdf", {});
  } catch (const wmr::InputError&) {
    // The expected outcome for broken input.
  }
  return 0;
}
