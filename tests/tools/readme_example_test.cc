// Tests that what the documentation pages quote is the real thing: the scenario guide's
// "Bring your own path" example is the shipped scenario byte for byte (the copy a user
// pastes is the one CI runs with `wmrsim check scenarios/`), and the command reference's
// log.csv column table is the code's own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/outputs/log_columns.h"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The first ```yaml block after `heading`, without its fences; "" when there is none.
std::string yaml_block_after(const std::string& markdown, const std::string& heading) {
  const std::size_t section = markdown.find("\n" + heading + "\n");
  if (section == std::string::npos) return "";
  const std::string fence = "```yaml\n";
  const std::size_t start = markdown.find(fence, section);
  if (start == std::string::npos) return "";
  const std::size_t end = markdown.find("```\n", start + fence.size());
  if (end == std::string::npos) return "";
  return markdown.substr(start + fence.size(), end - start - fence.size());
}

TEST(ReadmeExample, BringYourOwnPathShowsTheShippedScenario) {
  const fs::path root(WMRSIM_SOURCE_DIR);
  const std::string example =
      yaml_block_after(slurp(root / "scenarios/README.md"), "## Bring your own path");
  ASSERT_FALSE(example.empty())
      << "scenarios/README.md has no yaml block under ## Bring your own path";
  EXPECT_EQ(example, slurp(root / "scenarios/csv_circle.yaml"))
      << "copy scenarios/csv_circle.yaml into the example of scenarios/README.md";
}

TEST(ReadmeExample, TheLogColumnTableIsTheCodes) {
  const std::string page = slurp(fs::path(WMRSIM_SOURCE_DIR) / "tools/cli/README.md");
  const std::string begin = "<!-- log-columns:begin -->\n";
  const std::size_t start = page.find(begin);
  const std::size_t end = page.find("<!-- log-columns:end -->");
  ASSERT_NE(start, std::string::npos) << "tools/cli/README.md has no log-columns block";
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(page.substr(start + begin.size(), end - start - begin.size()),
            wmr::log_columns_markdown())
      << "paste `wmrsim reference --log-columns` between the log-columns markers of "
         "tools/cli/README.md";
}

}  // namespace
