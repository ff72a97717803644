#pragma once

#include <array>
#include <streambuf>

namespace wmr {

/// A std::streambuf that writes to a file descriptor through a 64 KiB buffer and keeps
/// the errno of the first failed write(), so that a full disk is seen at the write that
/// hit it (an ofstream only reports it at close). Does not own or close the descriptor.
class FileDescriptorBuffer final : public std::streambuf {
 public:
  explicit FileDescriptorBuffer(int fd);
  ~FileDescriptorBuffer() override;
  FileDescriptorBuffer(const FileDescriptorBuffer&) = delete;
  FileDescriptorBuffer& operator=(const FileDescriptorBuffer&) = delete;

  /// 0 while every write succeeded, else the errno of the first that failed.
  int error() const { return error_; }
  /// Writes out what is buffered; false on failure (see error()).
  bool flush_all();

 protected:
  int_type overflow(int_type c) override;
  int sync() override;

 private:
  bool write_out(const char* data, std::size_t size);

  int fd_;
  int error_{0};
  std::array<char, 1 << 16> buffer_{};
};

}  // namespace wmr
