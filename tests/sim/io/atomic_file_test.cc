// Tests atomic output files: nothing appears under the final name before commit(),
// commit() renames the temporary into place, an uncommitted file leaves nothing
// behind, and a folder that does not exist gives OutputError naming the path.
#include "sim/io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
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
  // Before commit only the hidden temporary exists, holding what was written so far.
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{".log.csv.tmp"}));
  EXPECT_EQ(read(folder_ / ".log.csv.tmp"), "t,x\n0,1\n");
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
  const std::string expected = (folder_ / "no_such_folder" / ".log.csv.tmp").string() +
                               ": cannot create (No such file or directory)";
  try {
    AtomicFile file(missing);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  EXPECT_THROW(write_file_atomically(missing, "x"), OutputError);
  EXPECT_TRUE(entries(folder_).empty());  // and the missing folder was not created
}

TEST_F(AtomicFileTest, CommitOntoAFolderThrowsAndCleansUp) {
  // rename() cannot replace a non-empty folder by a file: the commit fails with
  // OutputError naming the final path, and the temporary is removed on destruction.
  const fs::path blocked = folder_ / "out";
  fs::create_directories(blocked / "inside");
  {
    AtomicFile file(blocked);
    file.stream() << "x";
    try {
      file.commit();
      FAIL() << "no error";
    } catch (const OutputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(blocked.string() + ": cannot rename into place (", 0),
                0u)
          << e.what();
    }
  }
  EXPECT_EQ(entries(folder_), (std::vector<std::string>{"out"}));
  EXPECT_TRUE(fs::is_directory(blocked / "inside"));
}

}  // namespace
}  // namespace wmr
