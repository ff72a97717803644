#include "tools/cli/run_output_folder.h"

#include <system_error>

#include "sim/io/atomic_file.h"
#include "tools/cli/plot_script.h"

namespace wmr {

namespace {

void remove_output(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (ec) {
    throw OutputError(path.string() + ": cannot remove the previous run's file (" + ec.message() +
                      ")");
  }
}

}  // namespace

RunOutputFolder::RunOutputFolder(const std::filesystem::path& dir) : lock_(dir) {
  for (const char* name : {"log.csv", "summary.json", "report.md", "video.mp4"}) {
    remove_output(dir / name);
  }
  for (const std::string& plot : run_plot_names()) remove_output(dir / "plots" / plot);
}

}  // namespace wmr
