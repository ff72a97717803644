// Tests whole-file reads: only regular files are read (a FIFO must not block, a device
// must not be read without end), the size cap holds, and a read is whole or an error,
// never silently short.
#include "sim/io/text_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include "sim/io/input_error.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

class TextFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::path(::testing::TempDir()) / "text_file_test_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string error_of(const fs::path& path) {
    try {
      read_text_file(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }

  fs::path folder_;
};

TEST_F(TextFileTest, ReadsAWholeFile) {
  const std::string text = "name: x\n" + std::string(300000, '#') + "\nexpect: {}\n";
  std::ofstream(folder_ / "s.yaml", std::ios::binary) << text;
  EXPECT_EQ(read_text_file(folder_ / "s.yaml"), text);
}

TEST_F(TextFileTest, AFifoIsRefusedWithoutBlocking) {
  const fs::path fifo = folder_ / "scenario.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(fifo), fifo.string() + ": is a FIFO, expected a regular file");
}

TEST_F(TextFileTest, ADeviceIsRefused) {
  EXPECT_EQ(error_of("/dev/zero"), "/dev/zero: is a character device, expected a regular file");
}

TEST_F(TextFileTest, AFolderAndAMissingFileAreNamed) {
  EXPECT_EQ(error_of(folder_), folder_.string() + ": is a directory, expected a file");
  EXPECT_EQ(error_of(folder_ / "absent.yaml"),
            (folder_ / "absent.yaml").string() + ": no such file");
}

TEST_F(TextFileTest, ASparseFileOverTheCapIsRefusedBeforeReading) {
  const fs::path big = folder_ / "big.yaml";
  std::ofstream(big).close();
  fs::resize_file(big, kMaxTextFileBytes + 1);  // sparse: no disk used
  EXPECT_EQ(error_of(big), big.string() + ": larger than 256 MiB (" +
                               std::to_string(kMaxTextFileBytes + 1) +
                               " bytes), expected a text file");
}

// Address space limits do not mix with AddressSanitizer's shadow memory.
#if defined(__SANITIZE_ADDRESS__)
#define WMR_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WMR_UNDER_ASAN 1
#endif
#endif

#ifndef WMR_UNDER_ASAN
TEST_F(TextFileTest, AReadThatRunsOutOfMemoryIsAnErrorNotAShortText) {
  // A 64 MiB file read in a child whose address space is capped at 48 MiB above what
  // it uses: the text cannot be held. The old read (text << in.rdbuf()) swallowed the
  // allocation failure and returned the bytes read so far, so a trailing expect: block
  // vanished; now the read throws. The child reports 0 (threw), 1 (short text), 2 (whole).
  const fs::path file = folder_ / "long.yaml";
  {
    std::ofstream out(file, std::ios::binary);
    out << std::string(64 << 20, '#') << "\nexpect: {rms_position_error_m: {max: 0.01}}\n";
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::ifstream statm("/proc/self/statm");
    long pages = 0;
    statm >> pages;
    const rlim_t limit =
        static_cast<rlim_t>(pages) * static_cast<rlim_t>(getpagesize()) + (rlim_t{48} << 20);
    const rlimit cap{limit, limit};
    setrlimit(RLIMIT_AS, &cap);
    try {
      const std::string text = read_text_file(file);
      _exit(text.ends_with("max: 0.01}}\n") ? 2 : 1);
    } catch (const std::bad_alloc&) {
      _exit(0);
    } catch (...) {
      _exit(0);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 1) << "the read returned a short text";
}
#endif

}  // namespace
}  // namespace wmr
