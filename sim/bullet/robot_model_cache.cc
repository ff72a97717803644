#include "sim/bullet/robot_model_cache.h"

namespace wmr {

const RobotModel& RobotModelCache::get(const std::filesystem::path& urdf_file,
                                       const DriveJointNames& joints) {
  auto key = std::make_tuple(urdf_file.lexically_normal().string(), joints.left, joints.right);
  auto found = models_.find(key);
  if (found == models_.end()) {
    found = models_.emplace(std::move(key), load_robot_model(urdf_file, joints)).first;
  }
  return found->second;
}

}  // namespace wmr
