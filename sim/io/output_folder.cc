#include "sim/io/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>

#include "sim/io/atomic_file.h"

namespace wmr {

namespace {

std::string megabytes(std::uintmax_t bytes) {
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

}  // namespace

void create_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw OutputError(dir.string() + ": cannot create the output folder" +
                      (ec ? " (" + ec.message() + ")" : std::string()));
  }
}

OutputFolderLock::OutputFolderLock(const std::filesystem::path& dir, const std::string& lock_name)
    : path_(dir / lock_name) {
  create_output_folder(dir);
  // The holder removes the lock file when done, so a lock taken on a file that was
  // removed meanwhile is no lock: take it again on the file now at the path.
  for (int attempt = 0;; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
    if (fd_ < 0) {
      throw OutputError(path_.string() + ": cannot create the output folder's lock (" +
                        std::strerror(errno) + ")");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      fd_ = -1;
      if (error == EWOULDBLOCK) {
        throw OutputError(dir.string() + ": another wmrsim is writing into this folder (it holds " +
                          path_.string() + "); wait for it to end or choose another --out");
      }
      throw OutputError(path_.string() + ": cannot lock the output folder (" +
                        std::strerror(error) + ")");
    }
    struct stat held {
    }, now{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev) {
      return;
    }
    ::close(fd_);
    fd_ = -1;
    if (attempt > 100) {
      throw OutputError(path_.string() + ": cannot lock the output folder (it keeps changing)");
    }
  }
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still held: the next writer locks a fresh file
  ::close(fd_);
}

std::uintmax_t available_bytes(const std::filesystem::path& dir) {
  struct statvfs fs {};
  if (::statvfs(dir.c_str(), &fs) != 0) return std::numeric_limits<std::uintmax_t>::max();
  return static_cast<std::uintmax_t>(fs.f_bavail) * fs.f_frsize;
}

void require_free_space(const std::filesystem::path& dir, std::uintmax_t bytes,
                        const std::string& what) {
  const std::uintmax_t free = available_bytes(dir);
  if (free >= bytes) return;
  throw OutputError(dir.string() + ": not enough free space for " + what + " (about " +
                    megabytes(bytes) + " needed, " + megabytes(free) + " free)");
}

}  // namespace wmr
