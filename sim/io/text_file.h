#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace wmr {

/// The largest file read_text_file reads [bytes].
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{256} << 20;

/// Reads a whole text file. Throws InputError "FILE: <what is wrong>" when the path
/// does not exist, is not a regular file (a FIFO would block, a device never end), is
/// over kMaxTextFileBytes (a path to a disk image or /proc/kcore must not take the run's
/// memory), or a read fails; never returns less than the whole file.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace wmr
