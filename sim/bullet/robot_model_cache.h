#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <tuple>

#include "sim/bullet/robot_model.h"

namespace wmr {

/// Loads each (URDF file, drive joints) once: a sweep validates thousands of scenarios
/// that share one robot. Not thread-safe.
class RobotModelCache {
 public:
  /// load_robot_model's result, from the cache after the first call.
  const RobotModel& get(const std::filesystem::path& urdf_file, const DriveJointNames& joints);

 private:
  std::map<std::tuple<std::string, std::string, std::string>, RobotModel> models_;
};

}  // namespace wmr
