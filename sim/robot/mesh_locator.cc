#include "sim/robot/mesh_locator.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

namespace wmr {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> split_path_list(const char* value) {
  std::vector<fs::path> out;
  if (value == nullptr) return out;
  std::stringstream list(value);
  std::string item;
  while (std::getline(list, item, ':')) {
    if (!item.empty()) out.emplace_back(item);
  }
  return out;
}

bool is_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

/// The sub-folders of `folder` in name order (deterministic whatever the file system).
std::vector<fs::path> sub_folders(const fs::path& folder) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (!it->is_directory(type_ec) || type_ec) continue;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::string package_name(const fs::path& folder) {
  const fs::path manifest = folder / "package.xml";
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(manifest, ec);
  if (ec || bytes > kMaxPackageXmlBytes) return "";  // tinyxml2 would read all of it
  tinyxml2::XMLDocument document;
  if (document.LoadFile(manifest.string().c_str()) != tinyxml2::XML_SUCCESS) return "";
  const tinyxml2::XMLElement* package = document.RootElement();
  const tinyxml2::XMLElement* name = package ? package->FirstChildElement("name") : nullptr;
  if (name == nullptr || name->GetText() == nullptr) return "";
  std::string text = name->GetText();
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

MeshLocator::MeshLocator(std::vector<fs::path> extra_roots, const fs::path& urdf)
    : urdf_folder_(urdf.parent_path()), roots_(std::move(extra_roots)) {
  for (fs::path& root : split_path_list(std::getenv("ROS_PACKAGE_PATH"))) {
    roots_.push_back(std::move(root));
  }
  // A root named twice holds the same packages, found the first time.
  std::vector<fs::path> distinct, seen;
  for (fs::path& root : roots_) {
    fs::path normal = root.lexically_normal();
    if (!normal.has_filename() && normal.has_relative_path()) normal = normal.parent_path();
    if (std::find(seen.begin(), seen.end(), normal) != seen.end()) continue;
    seen.push_back(std::move(normal));
    distinct.push_back(std::move(root));
  }
  roots_ = std::move(distinct);
  ament_prefixes_ = split_path_list(std::getenv("AMENT_PREFIX_PATH"));

  const auto allow = [this](const fs::path& folder) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(folder.empty() ? fs::path(".") : folder, ec);
    if (!ec) allowed_folders_.push_back(canonical);
  };
  allow(urdf_folder_);
  std::error_code ec;
  fs::path up = fs::canonical(urdf_folder_.empty() ? fs::path(".") : urdf_folder_, ec);
  for (int level = 0; !ec && level < kMaxCrawlDepth && up.has_relative_path(); ++level) {
    if (is_file(up / "package.xml")) {
      allow(up);
      own_package_ = {package_name(up), up};
      break;
    }
    up = up.parent_path();
  }
  for (const fs::path& root : roots_) allow(root);
  for (const fs::path& prefix : ament_prefixes_) allow(prefix / "share");
}

std::optional<std::string> MeshLocator::refusal(const fs::path& file) const {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".stl" && extension != ".dae" && extension != ".obj" && extension != ".ply") {
    return "not a mesh file (expected .stl, .dae, .obj or .ply): " + file.string();
  }
  if (may_read(file)) return std::nullopt;
  return "outside the robot's folder, its package and the package roots: " + file.string() +
         " (meshes must live there; see robots/README.md, \"Bring your own robot\")";
}

bool MeshLocator::may_read(const fs::path& file) const {
  std::error_code ec;
  const fs::path canonical = fs::canonical(file, ec);
  if (ec) return true;  // missing: the caller says so
  for (const fs::path& folder : allowed_folders_) {
    const auto [end, rest] =
        std::mismatch(folder.begin(), folder.end(), canonical.begin(), canonical.end());
    if (end == folder.end()) return true;
  }
  return false;
}

MeshLocator::Result MeshLocator::locate_package(const std::string& name) {
  if (const std::optional<fs::path> package = find_package(name)) return {*package, ""};
  std::string searched;
  for (const fs::path& root : roots_) {
    if (!searched.empty()) searched += ':';
    searched += root.string();
  }
  return {std::nullopt,
          "no package '" + name + "' under the package roots (" +
              (searched.empty() ? "none: set ROS_PACKAGE_PATH or package_paths" : searched) + ")" +
              (crawl_cut_short_
                   ? "; the search stopped after " + std::to_string(kMaxCrawlFolders) + " folders"
                   : std::string())};
}

MeshLocator::Result MeshLocator::locate(const std::string& uri) {
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (uri.starts_with(kFile)) return {fs::path(uri.substr(kFile.size())), ""};
  if (uri.starts_with(kPackage)) {
    const std::string rest = uri.substr(kPackage.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    if (name.empty() || slash == std::string::npos) {
      return {std::nullopt, "expected package://NAME/path"};
    }
    const Result package = locate_package(name);
    if (!package.file) return package;
    return {*package.file / rest.substr(slash + 1), ""};
  }
  const auto scheme = uri.find("://");
  if (scheme != std::string::npos) {
    return {std::nullopt, "unsupported URI scheme '" + uri.substr(0, scheme) +
                              "://' (use package://, file:// or a path)"};
  }
  const fs::path path(uri);
  return {path.is_absolute() ? path : urdf_folder_ / path, ""};
}

std::optional<fs::path> MeshLocator::find_package(const std::string& name) {
  if (const auto cached = packages_.find(name); cached != packages_.end()) return cached->second;
  if (!crawled_) {
    crawled_.emplace();
    int visited = 0;  // in all roots together
    for (const fs::path& root : roots_) {
      // Depth-first, as rospack: a package folder ends the descent.
      std::vector<std::pair<fs::path, int>> pending{{root, 0}};
      while (!pending.empty()) {
        if (visited >= kMaxCrawlFolders) {
          crawl_cut_short_ = true;
          break;
        }
        auto [folder, depth] = pending.back();
        pending.pop_back();
        ++visited;
        if (is_file(folder / "CATKIN_IGNORE") || is_file(folder / "COLCON_IGNORE") ||
            is_file(folder / "AMENT_IGNORE")) {
          continue;
        }
        if (is_file(folder / "package.xml")) {
          const std::string found = package_name(folder);
          if (!found.empty()) crawled_->emplace(found, folder);  // the first root wins
          continue;
        }
        if (depth >= kMaxCrawlDepth) continue;
        std::vector<fs::path> children = sub_folders(folder);
        for (auto child = children.rbegin(); child != children.rend(); ++child) {
          pending.emplace_back(*child, depth + 1);
        }
      }
    }
  }
  std::optional<fs::path> result;
  if (const auto found = crawled_->find(name); found != crawled_->end()) {
    result = found->second;
  } else {
    for (const fs::path& prefix : ament_prefixes_) {
      const fs::path share = prefix / "share" / name;
      if (package_name(share) == name) {
        result = share;
        break;
      }
    }
  }
  // A description package names its own meshes package://NAME/...: with no root that
  // has NAME they resolve where the URDF lies, as a workspace holding it would.
  if (!result && !name.empty() && name == own_package_.first) result = own_package_.second;
  packages_.emplace(name, result);
  return result;
}

}  // namespace wmr
