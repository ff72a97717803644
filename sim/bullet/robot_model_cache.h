#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "sim/bullet/robot_model.h"

namespace wmr {

/// Loads each (URDF file, load options) once: a sweep validates thousands of scenarios
/// that share one robot. Not thread-safe.
class RobotModelCache {
 public:
  /// load_robot_model's result, from the cache after the first call.
  const RobotModel& get(const std::filesystem::path& urdf_file, const RobotLoadOptions& options);

 private:
  std::map<std::string, RobotModel> models_;  // by file and options, as text
};

}  // namespace wmr
