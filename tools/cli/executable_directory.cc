#include "tools/cli/executable_directory.h"

#include <system_error>

namespace wmr {

std::optional<std::filesystem::path> executable_directory() {
  std::error_code ec;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  return executable.parent_path();
}

}  // namespace wmr
