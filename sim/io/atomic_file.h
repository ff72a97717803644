#pragma once

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace wmr {

/// An output file or folder that cannot be written (unwritable folder, full disk).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file written under a temporary name in its final folder and renamed into place
/// by `commit()`, so that a reader (or a killed run) never sees a partial file under
/// the final name. Destroying an uncommitted AtomicFile removes the temporary.
class AtomicFile {
 public:
  /// Opens "<folder>/.<name>.tmp"; throws OutputError naming the path when it
  /// cannot be created.
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }

  /// Flushes, closes and renames to the final path; throws OutputError when
  /// any write failed (e.g. the disk is full).
  void commit();

  const std::filesystem::path& final_path() const { return final_path_; }

 private:
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  std::ofstream out_;
  bool committed_{false};
};

/// Writes `text` to `path` atomically.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace wmr
