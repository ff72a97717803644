#pragma once

#include <filesystem>

#include "sim/io/output_folder.h"

namespace wmr {

/// The output folder of one run (`run --out`, one scenario of `check`), held for the
/// run: created, locked against a second writer (OutputFolderLock), and emptied of the
/// files a previous run wrote there (log.csv, summary.json, report.md, video.mp4,
/// plots/*.png of run_plot_names(), frames/NNNNNN.png and frames/ when that empties it),
/// so that a rerun that fails part way never leaves
/// its new log beside an old summary, and its report never links an earlier run's
/// plots or video. Other files in the folder are left alone. Throws OutputError.
class RunOutputFolder {
 public:
  explicit RunOutputFolder(const std::filesystem::path& dir);

 private:
  OutputFolderLock lock_;
};

}  // namespace wmr
