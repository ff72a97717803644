#include "sim/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <system_error>
#include <vector>

#include "sim/io/file_descriptor_buffer.h"

namespace wmr {

namespace {

namespace fs = std::filesystem;

std::string errno_text(int error) { return std::strerror(error); }

/// `path` with a chain of symbolic links in its last component followed (at most 40,
/// as the kernel does); a dangling link gives the path it points to.
fs::path resolve_final_links(fs::path path) {
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(path, ec))) return path;
    const fs::path target = fs::read_symlink(path, ec);
    if (ec) return path;
    path = target.is_absolute() ? target : path.parent_path() / target;
  }
  throw OutputError(path.string() + ": too many levels of symbolic links");
}

fs::path folder_of(const fs::path& path) {
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

mode_t default_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

/// A name no other writer uses: pid and a per-process counter, retried on a clash.
fs::path unique_temporary_name(const fs::path& final_path, unsigned attempt) {
  static std::atomic<unsigned> counter{0};
  // Appended piecewise: "." + string trips GCC 12's false -Wrestrict warning.
  std::string name = ".";
  name.append(final_path.filename().string()).append(".").append(std::to_string(::getpid()));
  name.append("-").append(std::to_string(counter.fetch_add(1) + attempt)).append(".tmp");
  return folder_of(final_path) / name;
}

/// The descriptor that /dev/stdout, /dev/stderr, /dev/fd/N or /proc/self/fd/N names,
/// or -1: such a path means "this process's descriptor", which is written through (a
/// shell's `> file` must not be replaced by a rename).
int own_descriptor(const fs::path& path) {
  const std::string text = path.lexically_normal().string();
  if (text == "/dev/stdout") return STDOUT_FILENO;
  if (text == "/dev/stderr") return STDERR_FILENO;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const std::string_view rest = std::string_view(text).substr(
        text.starts_with(prefix) ? std::string_view(prefix).size() : text.size());
    if (rest.empty() || rest.find_first_not_of("0123456789") != std::string_view::npos ||
        rest.size() > 6) {
      continue;
    }
    return std::stoi(std::string(rest));
  }
  return -1;
}

}  // namespace

AtomicFile::AtomicFile(fs::path final_path) : final_path_(resolve_final_links(final_path)) {
  struct stat st {};
  if (const int own = own_descriptor(final_path); own >= 0) {
    std::fflush(nullptr);  // what the process printed comes first
    fd_ = ::fcntl(own, F_DUPFD_CLOEXEC, 0);
    if (fd_ < 0) {
      throw OutputError(final_path.string() + ": cannot write (" + errno_text(errno) + ")");
    }
    final_path_ = final_path;
    write_through_ = true;
  } else if (::stat(final_path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw OutputError(final_path_.string() + ": is a folder");
    if (!S_ISCHR(st.st_mode) && !S_ISFIFO(st.st_mode)) {
      throw OutputError(final_path_.string() +
                        ": exists and is not a regular file, a character device or a FIFO; "
                        "refusing to replace it");
    }
    // O_NONBLOCK: a FIFO without a reader is an error now, not a hang.
    fd_ = ::open(final_path_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) {
      throw OutputError(final_path_.string() + ": cannot write (" + errno_text(errno) + ")");
    }
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
    write_through_ = true;
  } else {
    const fs::path folder = folder_of(final_path_);
    fd_ = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd_ >= 0) {
      unnamed_ = true;
    } else {
      std::string pattern = ".";
      pattern.append(final_path_.filename().string()).append(".XXXXXX.tmp");
      const std::string name = (folder / pattern).string();
      std::vector<char> buffer(name.begin(), name.end());
      buffer.push_back('\0');
      fd_ = ::mkostemps(buffer.data(), 4, O_CLOEXEC);
      if (fd_ < 0) {
        throw OutputError(final_path_.string() + ": cannot create (" + errno_text(errno) + ")");
      }
      temp_path_ = buffer.data();
      ::fchmod(fd_, default_file_mode());
    }
  }
  buffer_ = std::make_unique<FileDescriptorBuffer>(fd_);
  out_.rdbuf(buffer_.get());
}

AtomicFile::~AtomicFile() {
  out_.rdbuf(nullptr);
  buffer_.reset();
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_path_.empty()) ::unlink(temp_path_.c_str());
}

void AtomicFile::throw_write_error(int error) const {
  throw OutputError(final_path_.string() + ": write failed (" + errno_text(error) + ")");
}

void AtomicFile::check() const {
  if (buffer_->error() != 0) throw_write_error(buffer_->error());
  if (!out_) throw_write_error(EIO);
}

void AtomicFile::commit() {
  if (committed_) return;
  if (!buffer_->flush_all() || !out_) throw_write_error(buffer_->error() ? buffer_->error() : EIO);
  if (write_through_) {
    committed_ = true;
    return;
  }
  if (unnamed_) {
    // Give the unnamed file a unique hidden name, then rename it over the final one
    // (linkat cannot replace an existing file).
    const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
    for (unsigned attempt = 0; temp_path_.empty(); ++attempt) {
      const fs::path name = unique_temporary_name(final_path_, attempt);
      if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
        temp_path_ = name;
      } else if (errno != EEXIST || attempt > 100) {
        throw OutputError(final_path_.string() + ": cannot name the written file (" +
                          errno_text(errno) + ")");
      }
    }
  }
  if (::close(fd_) != 0) {
    fd_ = -1;
    throw_write_error(errno);
  }
  fd_ = -1;
  if (::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    throw OutputError(final_path_.string() + ": cannot rename into place (" + errno_text(errno) +
                      ")");
  }
  committed_ = true;
}

void write_file_atomically(const fs::path& path, const std::string& text) {
  AtomicFile file(path);
  file.stream() << text;
  file.commit();
}

}  // namespace wmr
