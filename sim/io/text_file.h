#pragma once

#include <filesystem>
#include <string>

namespace wmr {

/// Reads a whole text file. Throws InputError "FILE: <what is wrong>" when the path
/// does not exist, is a directory, or cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace wmr
