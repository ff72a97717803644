// Tests the broken-input corpus in tests/data/bad: each scenario makes `wmrsim run`, and
// each sweep in bad/sweeps makes `wmrsim sweep`, exit 2 with exactly the one-line
// message of the folder's expected_errors.tsv, and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/registered_names.h"

namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(WMRSIM_SOURCE_DIR) / "tests/data/bad";

std::vector<std::pair<std::string, std::string>> expected_errors(const fs::path& corpus) {
  std::vector<std::pair<std::string, std::string>> cases;
  std::ifstream in(corpus / "expected_errors.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    cases.emplace_back(line.substr(0, tab),
                       wmr::testing::with_registered_names(line.substr(tab + 1)));
  }
  return cases;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t listed_files(const fs::path& corpus) {
  const auto cases = expected_errors(corpus);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    bool listed = false;
    for (const auto& [file, message] : cases) listed = listed || file == name;
    EXPECT_TRUE(listed) << name << " has no expected message";
  }
  EXPECT_EQ(files, cases.size()) << corpus;
  return files;
}

// Runs `wmrsim SUBCOMMAND FILE --out DIR` for every file of the corpus from inside it,
// so that messages name files as the table does.
void expect_corpus_messages(const fs::path& corpus, const std::string& subcommand) {
  // Its own folder (mkdtemp): a fixed name is shared with another checkout's run.
  std::string pattern =
      (fs::path(::testing::TempDir()) / ("bad_input_" + subcommand + "_XXXXXX")).string();
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  const fs::path scratch = pattern;
  for (const auto& [file, message] : expected_errors(corpus)) {
#ifndef WMRSIM_PYTHON_BRIDGE
    // A build without Python (sanitizers) has no bridge to load the python_* laws.
    if (file.rfind("python_", 0) == 0) continue;
#endif
    const fs::path out = scratch / ("out_" + file);
    const std::string command = "cd '" + corpus.string() + "' && '" + WMRSIM_BINARY + "' " +
                                subcommand + " '" + file + "' --out '" + out.string() + "' > '" +
                                (scratch / "stdout").string() + "' 2> '" +
                                (scratch / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << file;
    EXPECT_EQ(WEXITSTATUS(status), 2) << file;
    EXPECT_EQ(slurp(scratch / "stderr"), message + "\n") << file;
    EXPECT_EQ(slurp(scratch / "stdout"), "") << file;
    EXPECT_FALSE(fs::exists(out)) << file << " wrote " << out;
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(scratch);
}

TEST(BadInputCorpus, EveryFileIsListedAndTheCorpusIsLargeEnough) {
  const std::size_t scenarios = listed_files(kCorpus);
  const std::size_t sweeps = listed_files(kCorpus / "sweeps");
  EXPECT_GE(scenarios + sweeps, 25u);
}

TEST(BadInputCorpus, EachScenarioGivesItsMessageExitTwoAndWritesNothing) {
  expect_corpus_messages(kCorpus, "run");
}

TEST(BadInputCorpus, EachSweepGivesItsMessageExitTwoAndWritesNothing) {
  expect_corpus_messages(kCorpus / "sweeps", "sweep");
}

}  // namespace
