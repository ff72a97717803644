#include "sim/bullet/robot_model_cache.h"

namespace wmr {

const RobotModel& RobotModelCache::get(const std::filesystem::path& urdf_file,
                                       const RobotLoadOptions& options) {
  // NUL separates the parts: no file or joint name holds one.
  std::string key = urdf_file.lexically_normal().string();
  const auto append = [&key](char tag, const std::string& part) {
    key.push_back('\0');
    key.push_back(tag);
    key += part;
  };
  for (const std::string& joint : options.drive_joints.left) append('L', joint);
  for (const std::string& joint : options.drive_joints.right) append('R', joint);
  for (const auto& root : options.package_paths) append('P', root.string());
  auto found = models_.find(key);
  if (found == models_.end()) {
    found = models_.emplace(std::move(key), load_robot_model(urdf_file, options)).first;
  }
  return found->second;
}

}  // namespace wmr
