// Tests the output folder's lock (a second writer is refused with a message naming the
// folder, the lock goes with its holder, even a killed one) and the free-space check.
#include "sim/io/output_folder.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "sim/io/atomic_file.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::path(::testing::TempDir()) / "output_folder_test_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path folder_;
};

TEST_F(OutputFolderTest, ASecondWriterIsRefusedNamingTheFolder) {
  const fs::path out = folder_ / "run";
  std::optional<OutputFolderLock> first(std::in_place, out);
  EXPECT_TRUE(fs::is_directory(out));
  try {
    OutputFolderLock second(out);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), out.string() +
                                         ": another wmrsim is writing into this folder (it holds " +
                                         (out / ".wmrsim.lock").string() +
                                         "); wait for it to end or choose another --out");
  }
  first.reset();
  EXPECT_NO_THROW(OutputFolderLock again(out));
}

TEST_F(OutputFolderTest, ALockOfAnotherNameDoesNotConflict) {
  const OutputFolderLock shard0(folder_, ".shard-0.lock");
  EXPECT_NO_THROW(OutputFolderLock shard1(folder_, ".shard-1.lock"));
  EXPECT_THROW(OutputFolderLock again(folder_, ".shard-0.lock"), OutputError);
}

TEST_F(OutputFolderTest, AKilledHolderReleasesTheLock) {
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    new OutputFolderLock(folder_);
    const char byte = 1;
    (void)!write(ready[1], &byte, 1);
    pause();
    _exit(0);
  }
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  EXPECT_THROW(OutputFolderLock held(folder_), OutputError);  // held by the child
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_NO_THROW(OutputFolderLock after(folder_));
  close(ready[0]);
  close(ready[1]);
}

TEST_F(OutputFolderTest, AnUncreatableFolderIsAnOutputError) {
  write_file_atomically(folder_ / "file", "x");
  EXPECT_THROW(OutputFolderLock lock(folder_ / "file" / "run"), OutputError);
}

TEST_F(OutputFolderTest, FreeSpaceIsCheckedAgainstTheFileSystem) {
  const std::uintmax_t free = available_bytes(folder_);
  ASSERT_GT(free, 0u);
  EXPECT_NO_THROW(require_free_space(folder_, 1, "log.csv"));
  try {
    require_free_space(folder_, std::numeric_limits<std::uintmax_t>::max() / 2, "log.csv");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(folder_.string() + ": not enough free space for log.csv "
                                                             "(about ",
                                          0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace wmr
