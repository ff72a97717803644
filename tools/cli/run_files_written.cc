#include "tools/cli/run_files_written.h"

#include <system_error>
#include <vector>

#include "tools/cli/plot_script.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

// The PNG files directly in `dir`, leaving out temporaries (dot names).
long png_count(const fs::path& dir) {
  std::error_code ec;
  long count = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".png" && name[0] != '.' && e.is_regular_file(ec)) ++count;
  }
  return count;
}

}  // namespace

std::string run_files_written(const fs::path& out) {
  std::error_code ec;
  std::vector<std::string> files;
  for (const char* name : {"log.csv", "summary.json"}) {
    if (fs::is_regular_file(out / name, ec)) files.emplace_back(name);
  }
  if (const long frames = png_count(out / "frames"); frames > 0) {
    files.push_back("frames/ (" + std::to_string(frames) + " PNG)");
  }
  if (fs::is_regular_file(out / "video.mp4", ec)) files.emplace_back("video.mp4");
  long plots = 0;
  for (const std::string& name : run_plot_names()) {
    plots += fs::is_regular_file(out / "plots" / name, ec) ? 1 : 0;
  }
  if (plots > 0) files.push_back("plots/ (" + std::to_string(plots) + " PNG)");
  if (fs::is_regular_file(out / "report.md", ec)) files.emplace_back("report.md");

  std::string text;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (i > 0) text += i + 1 == files.size() ? " and " : ", ";
    text += files[i];
  }
  return text.empty() ? "nothing" : text;
}

}  // namespace wmr
