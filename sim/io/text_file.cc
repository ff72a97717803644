#include "sim/io/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "sim/io/input_error.h"

namespace wmr {

namespace {

/// Closes a descriptor on every way out.
struct ClosingDescriptor {
  int fd;
  ~ClosingDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO";
  if (S_ISCHR(mode)) return "is a character device";
  if (S_ISBLK(mode)) return "is a block device";
  if (S_ISSOCK(mode)) return "is a socket";
  return "is not a regular file";
}

}  // namespace

std::string read_text_file(const std::filesystem::path& path) {
  // stat first: opening a FIFO would block until a writer comes, even with O_NONBLOCK
  // a device could be read forever; only regular files are read.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw InputError(path.string() + ": no such file");
    throw InputError(path.string() + ": cannot be read (" + std::strerror(errno) + ")");
  }
  if (S_ISDIR(st.st_mode)) {
    throw InputError(path.string() + ": is a directory, expected a file");
  }
  if (!S_ISREG(st.st_mode)) {
    throw InputError(path.string() + ": " + file_kind(st.st_mode) + ", expected a regular file");
  }
  // O_NONBLOCK: should the path have become a FIFO since the stat, open() returns.
  const ClosingDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) {
    throw InputError(path.string() + ": cannot be read (" + std::strerror(errno) + ")");
  }
  if (::fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    throw InputError(path.string() + ": " + file_kind(st.st_mode) + ", expected a regular file");
  }
  const auto too_large = [&](std::uintmax_t bytes) {
    return InputError(path.string() + ": larger than " + std::to_string(kMaxTextFileBytes >> 20) +
                      " MiB (" + std::to_string(bytes) + " bytes), expected a text file");
  };
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > kMaxTextFileBytes) throw too_large(size);
  // Read to the end, whatever the size said (a file that grows is read as it is now),
  // and never past the cap; every byte read or an error, never a silent short read.
  std::string text(static_cast<std::size_t>(size), '\0');
  std::size_t used = 0;
  while (true) {
    if (used == text.size()) {
      if (text.size() >= kMaxTextFileBytes) {
        char probe = 0;
        const ssize_t more = ::read(file.fd, &probe, 1);
        if (more == 0) break;
        if (more > 0) throw too_large(text.size() + 1);
        if (errno == EINTR) continue;
        throw InputError(path.string() + ": read failed (" + std::strerror(errno) + ")");
      }
      text.resize(std::min<std::size_t>(kMaxTextFileBytes, text.size() + 4096));
    }
    const ssize_t got = ::read(file.fd, text.data() + used, text.size() - used);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw InputError(path.string() + ": read failed (" + std::strerror(errno) + ")");
    }
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
  }
  text.resize(used);
  return text;
}

}  // namespace wmr
