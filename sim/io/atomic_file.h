#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

namespace wmr {

class FileDescriptorBuffer;

/// An output file or folder that cannot be written (unwritable folder, full disk, a
/// folder another wmrsim is writing). Exit code 5 (sim/run/run_status.h).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file written under a temporary name in its final folder and renamed into place
/// by `commit()`, so that a reader (or a killed run) never sees a partial file under
/// the final name. Destroying an uncommitted AtomicFile removes the temporary.
///
/// The temporary is unnamed (O_TMPFILE: a killed run leaves nothing behind) where the
/// file system allows, else a unique ".<name>.XXXXXX.tmp" (mkstemp), so that two
/// writers of one path never share a temporary. A final path that is a symbolic link
/// is resolved first (the link stays, its target is replaced). An existing character
/// device or FIFO (/dev/null, /dev/stdout, a pipe) is written through, never replaced;
/// any other existing path that is not a regular file is refused.
class AtomicFile {
 public:
  /// Throws OutputError naming the path when the temporary cannot be created or the
  /// final path may not be replaced.
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }

  /// Throws OutputError when a write has failed so far (e.g. the disk is full).
  void check() const;

  /// Flushes, closes and renames to the final path; throws OutputError when
  /// any write failed (e.g. the disk is full).
  void commit();

  /// The path written: the one given, or the target of the symbolic link it names.
  const std::filesystem::path& final_path() const { return final_path_; }

 private:
  [[noreturn]] void throw_write_error(int error) const;

  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;  // empty while unnamed (O_TMPFILE) or writing through
  int fd_{-1};
  bool unnamed_{false};
  bool write_through_{false};
  std::unique_ptr<FileDescriptorBuffer> buffer_;
  std::ostream out_{nullptr};
  bool committed_{false};
};

/// Writes `text` to `path` atomically.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace wmr
