#include "tools/cli/run_output_folder.h"

#include <string>
#include <system_error>
#include <vector>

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

// A frame's name as the renderer writes it: six digits and ".png".
bool is_frame_name(const std::string& name) {
  if (name.size() != 10 || name.substr(6) != ".png") return false;
  for (std::size_t i = 0; i < 6; ++i) {
    if (name[i] < '0' || name[i] > '9') return false;
  }
  return true;
}

// The previous run's frames/NNNNNN.png, and the folder when nothing else is in it: a rerun
// without --frames must not show an earlier run's frames (check's index.html took the last
// one as the thumbnail of a run that rendered nothing).
void remove_frames(const std::filesystem::path& frames) {
  std::error_code ec;
  if (!std::filesystem::is_directory(std::filesystem::symlink_status(frames, ec))) return;
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(frames, ec)) {
    if (is_frame_name(entry.path().filename().string())) found.push_back(entry.path());
  }
  for (const std::filesystem::path& frame : found) remove_output(frame);
  if (std::filesystem::is_empty(frames, ec)) remove_output(frames);
}

}  // namespace

RunOutputFolder::RunOutputFolder(const std::filesystem::path& dir) : lock_(dir) {
  for (const char* name : {"log.csv", "summary.json", "report.md", "video.mp4"}) {
    remove_output(dir / name);
  }
  for (const std::string& plot : run_plot_names()) remove_output(dir / "plots" / plot);
  remove_frames(dir / "frames");
}

}  // namespace wmr
