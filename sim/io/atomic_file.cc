#include "sim/io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace wmr {

namespace {

/// "<folder>/.<name>.tmp": hidden, in the final folder so that rename() stays atomic.
std::filesystem::path temporary_path_for(const std::filesystem::path& final_path) {
  std::string name = ".";
  name += final_path.filename().string();
  name += ".tmp";
  return final_path.parent_path() / name;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path)
    : final_path_(std::move(final_path)), temp_path_(temporary_path_for(final_path_)) {
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw OutputError(temp_path_.string() + ": cannot create (" + std::strerror(errno) + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
  }
}

void AtomicFile::commit() {
  out_.flush();
  out_.close();
  if (out_.fail()) {
    throw OutputError(temp_path_.string() + ": write failed (" + std::strerror(errno) + ")");
  }
  std::error_code ec;
  std::filesystem::rename(temp_path_, final_path_, ec);
  if (ec) {
    throw OutputError(final_path_.string() + ": cannot rename into place (" + ec.message() + ")");
  }
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  AtomicFile file(path);
  file.stream() << text;
  file.commit();
}

}  // namespace wmr
