#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wmr {

/// Finds the files that URDF mesh URIs name, and the package folders xacro's $(find)
/// names, as ROS tools do:
/// - `package://NAME/rest`: NAME is the package whose package.xml says <name>NAME</name>,
///   searched like rospack / catkin crawl ROS_PACKAGE_PATH: each root in order (the
///   caller's extra roots first, then $ROS_PACKAGE_PATH, colon-separated; then
///   $AMENT_PREFIX_PATH's share/NAME as ament installs them), depth first in name order;
///   a folder holding a package.xml is a package and is not descended further; folders
///   holding CATKIN_IGNORE, COLCON_IGNORE or AMENT_IGNORE, and hidden folders, are
///   skipped. The first root that has the package wins. When none has it (nor an ament
///   prefix), the package that holds the URDF (the nearest folder above it with a package.xml) is
///   NAME when its package.xml says so: a description package finds its own meshes with no root
///   set.
/// - `file:///abs/path`: that path;
/// - anything else: a path, relative to the URDF's folder unless absolute.
/// Other schemes (http://, model://) are not resolved.
/// A root named twice is searched once. The crawl stops at kMaxCrawlDepth levels and
/// kMaxCrawlFolders folders in all the roots together, so that a root of / (or many
/// roots) cannot hang a run; a package.xml over kMaxPackageXmlBytes is not read. Not
/// thread-safe (caches packages found).
class MeshLocator {
 public:
  static constexpr int kMaxCrawlDepth = 8;
  static constexpr int kMaxCrawlFolders = 20000;

  /// `extra_roots` are searched before the environment's.
  MeshLocator(std::vector<std::filesystem::path> extra_roots, const std::filesystem::path& urdf);

  /// The file `uri` names, or an explanation of why none: "no package 'NAME' in
  /// ROS_PACKAGE_PATH (...)", "unsupported scheme ...". Does not check that it exists.
  struct Result {
    std::optional<std::filesystem::path> file;
    std::string why_not;  // when !file
  };
  Result locate(const std::string& uri);

  /// The folder of package `name` (searched as for `package://NAME/`), or why none. What
  /// xacro's `$(find NAME)` gives.
  Result locate_package(const std::string& name);

  /// Why `file` (what locate() gave) may not be read as a mesh, or nothing when it may:
  /// its extension must be a mesh format (.stl, .dae, .obj, .ply, any case), and the file,
  /// its symbolic links followed, must lie inside the URDF's folder, the package that
  /// holds the URDF (the nearest folder above it with a package.xml), a package root
  /// (the extra roots, $ROS_PACKAGE_PATH) or an ament prefix's share/ folder. A URDF
  /// must not make a run read (and report on) arbitrary files of the machine.
  std::optional<std::string> refusal(const std::filesystem::path& file) const;

  /// Whether `file`, its symbolic links followed, lies inside the folders refusal()
  /// allows (true for a missing file: the caller says it is missing). Files a xacro
  /// includes or loads must lie there too.
  bool may_read(const std::filesystem::path& file) const;

  /// The roots searched for packages, in order (for messages).
  const std::vector<std::filesystem::path>& roots() const { return roots_; }

 private:
  std::optional<std::filesystem::path> find_package(const std::string& name);

  std::filesystem::path urdf_folder_;
  std::vector<std::filesystem::path> allowed_folders_;  // canonical; see refusal()
  std::vector<std::filesystem::path> roots_;
  std::vector<std::filesystem::path> ament_prefixes_;
  // The package holding the URDF: (its package.xml's name, its folder); ("", "") if none.
  std::pair<std::string, std::filesystem::path> own_package_;
  std::map<std::string, std::optional<std::filesystem::path>> packages_;
  std::optional<std::map<std::string, std::filesystem::path>> crawled_;  // name -> folder
  bool crawl_cut_short_{false};  // kMaxCrawlFolders reached before every root was searched
};

/// The largest package.xml that package_name() reads [bytes].
inline constexpr std::uintmax_t kMaxPackageXmlBytes = 1 << 20;

/// The <name> of the package.xml in `folder`, or "" when it has none or it is unreadable.
std::string package_name(const std::filesystem::path& folder);

}  // namespace wmr
