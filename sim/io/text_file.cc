#include "sim/io/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/io/input_error.h"

namespace wmr {

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    throw InputError(path.string() + ": no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(path.string() + ": is a directory, expected a file");
  }
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMaxTextFileBytes) {
      throw InputError(path.string() + ": larger than " + std::to_string(kMaxTextFileBytes >> 20) +
                       " MiB (" + std::to_string(bytes) + " bytes), expected a text file");
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string() + ": cannot be read (" + std::strerror(errno) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw InputError(path.string() + ": read failed (" + std::strerror(errno) + ")");
  }
  return text.str();
}

}  // namespace wmr
