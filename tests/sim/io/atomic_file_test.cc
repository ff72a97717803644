// Tests atomic output files: nothing appears under the final name before commit(),
// commit() renames the temporary into place, an uncommitted file leaves nothing
// behind (not even when the writer is killed), two writers never share a temporary,
// symbolic links are followed and devices written through, a failed write is seen at
// once, and a folder that does not exist gives OutputError naming the path.
#include "sim/io/atomic_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace wmr {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A fresh, empty folder per test, removed afterwards.
class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::path(::testing::TempDir()) /
              ("atomic_file_test_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path folder_;
};

TEST_F(AtomicFileTest, CommitRenamesTheTemporaryIntoPlace) {
  const fs::path final_path = folder_ / "log.csv";
  AtomicFile file(final_path);
  EXPECT_EQ(file.final_path(), final_path);
  file.stream() << "t,x\n0,1\n";
  file.stream().flush();
  // Before commit nothing is under the final name (and with O_TMPFILE nothing at all).
  EXPECT_FALSE(fs::exists(final_path));
  file.commit();
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{"log.csv"}));
  EXPECT_EQ(read(final_path), "t,x\n0,1\n");
}

TEST_F(AtomicFileTest, CommittedFileOutlivesTheObject) {
  {
    AtomicFile file(folder_ / "summary.json");
    file.stream() << "{}\n";
    file.commit();
  }
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{"summary.json"}));
  EXPECT_EQ(read(folder_ / "summary.json"), "{}\n");
}

TEST_F(AtomicFileTest, DestroyingWithoutCommitLeavesNothing) {
  {
    AtomicFile file(folder_ / "log.csv");
    file.stream() << "partial";
  }
  EXPECT_TRUE(entries(folder_).empty());
}

TEST_F(AtomicFileTest, DestroyingWithoutCommitKeepsTheOldFile) {
  // A run killed half way (here: never committed) leaves the previous output intact.
  write_file_atomically(folder_ / "log.csv", "old\n");
  {
    AtomicFile file(folder_ / "log.csv");
    file.stream() << "new but unfinished";
  }
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{"log.csv"}));
  EXPECT_EQ(read(folder_ / "log.csv"), "old\n");
}

TEST_F(AtomicFileTest, WriteFileAtomicallyReplacesTheOldContent) {
  const fs::path path = folder_ / "report.md";
  write_file_atomically(path, "a much longer first version\n");
  write_file_atomically(path, "short\n");
  EXPECT_EQ(read(path), "short\n");  // truncated, not overwritten in place
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{"report.md"}));
}

TEST_F(AtomicFileTest, MissingFolderThrowsOutputErrorNamingThePath) {
  const fs::path missing = folder_ / "no_such_folder" / "log.csv";
  const std::string expected = missing.string() + ": cannot create (No such file or directory)";
  try {
    AtomicFile file(missing);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  EXPECT_THROW(write_file_atomically(missing, "x"), OutputError);
  EXPECT_TRUE(entries(folder_).empty());  // and the missing folder was not created
}

TEST_F(AtomicFileTest, AFolderAtTheFinalPathIsRefusedAndKept) {
  const fs::path blocked = folder_ / "out";
  fs::create_directories(blocked / "inside");
  try {
    AtomicFile file(blocked);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), blocked.string() + ": is a folder");
  }
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{"out"}));
  EXPECT_TRUE(fs::is_directory(blocked / "inside"));
}

TEST_F(AtomicFileTest, TwoWritersOfOnePathNeverMixTheirBytes) {
  // Two runs sharing --out once shared one fixed temporary, truncated on open: the
  // committed file held the second writer's bytes over the first one's. Each writer's
  // file is now its own; the last commit wins whole.
  const fs::path path = folder_ / "log.csv";
  const std::string long_text(100000, 'a');
  const std::string short_text = "short\n";
  AtomicFile first(path);
  AtomicFile second(path);
  first.stream() << long_text;
  second.stream() << short_text;
  second.commit();
  EXPECT_EQ(read(path), short_text);
  first.commit();
  EXPECT_EQ(read(path), long_text);
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{"log.csv"}));
}

TEST_F(AtomicFileTest, AKilledWriterLeavesNoTemporary) {
  // The child writes and dies without commit or destructors, as kill -9 leaves it.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto* file = new AtomicFile(folder_ / "log.csv");
    file->stream() << std::string(200000, 'x');
    file->stream().flush();
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  // O_TMPFILE (ext4, tmpfs, xfs, btrfs) leaves nothing; elsewhere a unique hidden
  // ".log.csv.XXXXXX.tmp" may stay, never a file under the final name.
  for (const std::string& name : entries(folder_)) {
    EXPECT_TRUE(name.starts_with(".log.csv.") && name.ends_with(".tmp")) << name;
  }
  EXPECT_FALSE(fs::exists(folder_ / "log.csv"));
}

TEST_F(AtomicFileTest, ASymbolicLinkIsFollowedAndKept) {
  const fs::path target = folder_ / "target.csv";
  const fs::path link = folder_ / "link.csv";
  write_file_atomically(target, "old\n");
  fs::create_symlink("target.csv", link);
  write_file_atomically(link, "new\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(read(target), "new\n");
}

TEST_F(AtomicFileTest, ACharacterDeviceIsWrittenThroughNeverReplaced) {
  // `--junit /dev/null` as root once renamed a regular file over /dev/null; here a link
  // to it stands for the device (the test needs no root).
  const fs::path link = folder_ / "null";
  fs::create_symlink("/dev/null", link);
  write_file_atomically(link, "<testsuites/>\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{"null"}));
}

TEST_F(AtomicFileTest, AFifoIsWrittenThroughToItsReader) {
  const fs::path fifo = folder_ / "pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Without a reader: an error at once, not a hang.
  EXPECT_THROW(write_file_atomically(fifo, "x"), OutputError);
  std::string received;
  std::thread reader([&] { received = read(fifo); });
  // The reader opens the FIFO in its own time: retry until it is there.
  for (int attempt = 0;; ++attempt) {
    try {
      write_file_atomically(fifo, "through the pipe\n");
      break;
    } catch (const OutputError&) {
      ASSERT_LT(attempt, 500);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  struct stat st {};
  ASSERT_EQ(stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST_F(AtomicFileTest, AFailedWriteIsSeenAtTheWriteNotOnlyAtCommit) {
  // /dev/full fails every write with ENOSPC, as a full disk does.
  const fs::path link = folder_ / "full";
  fs::create_symlink("/dev/full", link);
  AtomicFile file(link);
  file.stream() << std::string(1 << 17, 'x');  // more than the 64 KiB buffer
  try {
    file.check();
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/full: write failed (No space left on device)");
  }
  EXPECT_THROW(file.commit(), OutputError);
}

TEST_F(AtomicFileTest, ASocketIsRefused) {
  const fs::path socket_path = folder_ / "socket";
  const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_THROW(write_file_atomically(socket_path, "x"), OutputError);
  close(fd);
  struct stat st {};
  ASSERT_EQ(stat(socket_path.c_str(), &st), 0);
  EXPECT_TRUE(S_ISSOCK(st.st_mode));
}

}  // namespace
}  // namespace wmr
