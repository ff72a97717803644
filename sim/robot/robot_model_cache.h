#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "sim/robot/robot_model.h"

namespace wmr {

/// Loads each (URDF file, load options) once, and digests each robot's files once: a
/// sweep validates thousands of scenarios that share one robot. Not thread-safe.
class RobotModelCache {
 public:
  /// load_robot_model's result, from the cache after the first call.
  const RobotModel& get(const std::filesystem::path& urdf_file, const RobotLoadOptions& options);

  /// A hash (FNV-1a) of what `model` was read from: its URDF's bytes, each file xacro
  /// read and each mesh's path and bytes, from the cache after the first call for the same files.
  /// Throws InputError when a file cannot be read.
  std::uint64_t files_digest(const RobotModel& model);

 private:
  std::map<std::string, RobotModel> models_;      // by file and options, as text
  std::map<std::string, std::uint64_t> digests_;  // by URDF and mesh files
};

}  // namespace wmr
