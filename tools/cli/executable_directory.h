#pragma once

#include <filesystem>
#include <optional>

namespace wmr {

/// The folder of the running executable (/proc/self/exe): where wmrsim finds what it
/// ships beside itself, in the build tree and after `cmake --install` alike. nullopt
/// without /proc.
std::optional<std::filesystem::path> executable_directory();

}  // namespace wmr
