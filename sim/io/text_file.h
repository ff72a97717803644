#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace wmr {

/// The largest file read_text_file reads [bytes].
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{256} << 20;

/// Reads a whole text file. Throws InputError "FILE: <what is wrong>" when the path
/// does not exist, is a directory, is a regular file over kMaxTextFileBytes (a path to
/// a disk image or /proc/kcore must not take the run's memory), or cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace wmr
