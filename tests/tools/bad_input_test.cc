// Tests the broken-input corpus in tests/data/bad: each file makes `wmrsim run` exit 2
// with exactly the one-line message in expected_errors.tsv and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(WMRSIM_SOURCE_DIR) / "tests/data/bad";

std::vector<std::pair<std::string, std::string>> expected_errors() {
  std::vector<std::pair<std::string, std::string>> cases;
  std::ifstream in(kCorpus / "expected_errors.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    cases.emplace_back(line.substr(0, tab), line.substr(tab + 1));
  }
  return cases;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(BadInputCorpus, EveryFileIsListedAndTheCorpusIsLargeEnough) {
  const auto cases = expected_errors();
  std::size_t scenarios = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".yaml") continue;
    ++scenarios;
    const std::string name = entry.path().filename().string();
    bool listed = false;
    for (const auto& [file, message] : cases) listed = listed || file == name;
    EXPECT_TRUE(listed) << name << " has no expected message";
  }
  EXPECT_EQ(scenarios, cases.size());
  EXPECT_GE(cases.size(), 25u);
}

TEST(BadInputCorpus, EachGivesItsMessageExitTwoAndWritesNothing) {
  const fs::path scratch = fs::path(::testing::TempDir()) / "bad_input";
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  for (const auto& [file, message] : expected_errors()) {
    const fs::path out = scratch / ("out_" + file);
    // Run from the corpus folder so that messages name files as the table does.
    const std::string command = "cd '" + kCorpus.string() + "' && '" + WMRSIM_BINARY + "' run '" +
                                file + "' --out '" + out.string() + "' > '" +
                                (scratch / "stdout").string() + "' 2> '" +
                                (scratch / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << file;
    EXPECT_EQ(WEXITSTATUS(status), 2) << file;
    EXPECT_EQ(slurp(scratch / "stderr"), message + "\n") << file;
    EXPECT_EQ(slurp(scratch / "stdout"), "") << file;
    EXPECT_FALSE(fs::exists(out)) << file << " wrote " << out;
  }
}

}  // namespace
