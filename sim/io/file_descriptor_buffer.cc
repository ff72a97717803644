#include "sim/io/file_descriptor_buffer.h"

#include <unistd.h>

#include <cerrno>

namespace wmr {

FileDescriptorBuffer::FileDescriptorBuffer(int fd) : fd_(fd) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

FileDescriptorBuffer::~FileDescriptorBuffer() = default;

bool FileDescriptorBuffer::write_out(const char* data, std::size_t size) {
  while (size > 0 && error_ == 0) {
    const ssize_t written = ::write(fd_, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      error_ = errno;
    } else if (written == 0) {
      error_ = EIO;
    } else {
      data += written;
      size -= static_cast<std::size_t>(written);
    }
  }
  return error_ == 0;
}

bool FileDescriptorBuffer::flush_all() {
  const bool ok = write_out(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return ok;
}

FileDescriptorBuffer::int_type FileDescriptorBuffer::overflow(int_type c) {
  if (!flush_all()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int FileDescriptorBuffer::sync() { return flush_all() ? 0 : -1; }

}  // namespace wmr
