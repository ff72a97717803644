#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/run/metrics.h"
#include "sim/run/run_status.h"
#include "sim/scenario/sweep.h"

namespace wmr {

/// The output folder of a sweep (or of one shard of it), and the table it builds:
///   sweep.manifest            which sweep this is (fingerprint, run count, header)
///   runs/<index>.csv          one finished run's row, written atomically as it ends
///   results.csv               the header and every run's row, sorted by index
///   results-shard-I-of-N.csv  the same for the rows of one shard
/// Rows only ever appear whole under their final names, so a folder can be resumed
/// after any interruption and shard folders (or one shared folder) can be merged.

/// "index,seed,<parameters>,<metric_names()>,status" and a newline.
std::string results_header(const Sweep& sweep);

/// One row of results.csv, newline-terminated. `metrics` unset leaves the metric
/// fields empty. Numbers are written in their shortest exact form.
/// A run that threw (kError) or whose worker crashed (kCrashed) has no metrics.
std::string results_row(const SweepRun& run, const std::optional<Metrics>& metrics,
                        RunStatus status);

/// What sweep.manifest records; two folders with equal manifests hold the same sweep.
struct SweepManifest {
  std::string name;
  std::uint64_t fingerprint{0};
  std::uint64_t runs{0};
  std::string header;  // results_header(), newline-terminated

  bool operator==(const SweepManifest&) const = default;
};

/// The manifest of `sweep` as this program runs it: its fingerprint also covers the
/// program's own bytes (program_identity()).
SweepManifest manifest_of(const Sweep& sweep);

/// A hash of this program's executable (/proc/self/exe), read once: two builds that
/// might compute different numbers never share a sweep folder.
std::uint64_t program_identity();

/// Reads `dir`/sweep.manifest; nullopt when there is none. Throws InputError when it
/// is malformed.
std::optional<SweepManifest> read_manifest(const std::filesystem::path& dir);

/// Creates `dir` and `dir`/runs and writes the manifest when missing (safe when shards
/// share the folder). Throws InputError when `dir` holds another sweep, OutputError
/// when it cannot be written.
void prepare_sweep_folder(const std::filesystem::path& dir, const SweepManifest& manifest);

/// Writes one finished run's row atomically to `dir`/runs/<index>.csv, followed by a
/// line sealing it: a hash of the row keyed by the manifest's fingerprint.
void write_run_row(const std::filesystem::path& dir, std::uint64_t index, const std::string& row,
                   const SweepManifest& manifest);

/// True when `dir`/runs holds a row file for run `index` (written or not by this process).
bool has_run_row(const std::filesystem::path& dir, std::uint64_t index);

/// The rows found in `dir`/runs, and why each row file there was not taken.
struct RunRows {
  std::map<std::uint64_t, std::string> rows;  // by index
  std::vector<std::string> rejected;          // "FILE: why" for each row file refused
};

/// Every finished run's row in `dir`/runs. A row file is refused (listed in `rejected`)
/// when its seal does not match (edited, cut, or from another sweep), it is not one CSV
/// record of the header's field count starting with its index, its index is beyond the
/// sweep, or its status is not one a run ends with. Other names are ignored.
RunRows read_run_rows(const std::filesystem::path& dir, const SweepManifest& manifest);

/// The status of a row (its last field); kError for a field that names none (read_run_rows
/// keeps only rows whose status it knows).
RunStatus row_status(const std::string& row);

/// Writes header + rows (in index order) atomically to `path`.
void write_results_table(const std::filesystem::path& path, const std::string& header,
                         const std::map<std::uint64_t, std::string>& rows);

}  // namespace wmr
