#include "sim/robot/robot_model_cache.h"

#include "sim/io/fnv1a.h"
#include "sim/io/text_file.h"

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
  // An arg's name is length-prefixed: a value may hold any byte, NUL included.
  for (const auto& [name, value] : options.xacro_args) {
    append('A', std::to_string(name.size()) + ':' + name + value);
  }
  auto found = models_.find(key);
  if (found == models_.end()) {
    found = models_.emplace(std::move(key), load_robot_model(urdf_file, options)).first;
  }
  return found->second;
}

std::uint64_t RobotModelCache::files_digest(const RobotModel& model) {
  // By the files themselves: package roots may resolve one URDF's meshes differently.
  std::string key = model.source.lexically_normal().string();
  for (const std::filesystem::path& file : model.xacro_files) {
    key.push_back('\0');
    key += file.string();
  }
  for (const RobotMesh& mesh : model.meshes) {
    key.push_back('\0');
    key += mesh.file.string();
  }
  auto found = digests_.find(key);
  if (found == digests_.end()) {
    std::uint64_t digest = fnv1a_field(kFnv1aOffset, read_text_file(model.source));
    for (const std::filesystem::path& file : model.xacro_files) {
      digest = fnv1a_field(digest, file.string());
      digest = fnv1a_field(digest, read_text_file(file));
    }
    for (const RobotMesh& mesh : model.meshes) {
      digest = fnv1a_field(digest, mesh.file.string());
      digest = fnv1a_field(digest, read_text_file(mesh.file));
    }
    found = digests_.emplace(std::move(key), digest).first;
  }
  return found->second;
}

}  // namespace wmr
