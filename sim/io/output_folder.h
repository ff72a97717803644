#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace wmr {

/// An output folder held by one writer: creates `dir` (and its parents) and takes an
/// exclusive advisory lock (flock) on `dir`/`lock_name`, held until destruction or
/// process exit (so a killed writer never leaves the folder locked). A second writer
/// of the same folder gets OutputError "DIR: another wmrsim is writing into this
/// folder ..." instead of mixing its files with the first one's. The holder removes the
/// (hidden, empty) lock file when done; one left by a killed holder locks nothing.
/// Throws OutputError when the folder cannot be created or locked.
class OutputFolderLock {
 public:
  explicit OutputFolderLock(const std::filesystem::path& dir,
                            const std::string& lock_name = ".wmrsim.lock");
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_{-1};
};

/// Creates `dir` and its parents; throws OutputError naming it when it cannot.
void create_output_folder(const std::filesystem::path& dir);

/// Bytes an unprivileged writer may still put on the file system of `dir` (statvfs);
/// UINTMAX_MAX when it cannot be asked.
std::uintmax_t available_bytes(const std::filesystem::path& dir);

/// Throws OutputError "DIR: not enough free space for WHAT (about N MB needed, M MB
/// free)" when the file system of `dir` has less than `bytes` available.
void require_free_space(const std::filesystem::path& dir, std::uintmax_t bytes,
                        const std::string& what);

}  // namespace wmr
