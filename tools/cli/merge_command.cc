#include "tools/cli/merge_command.h"

#include <cstdio>
#include <memory>
#include <vector>

#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/io/output_folder.h"
#include "sim/run/run_status.h"
#include "sim/scenario/sweep_results.h"
#include "tools/cli/command_guard.h"

namespace wmr {
namespace {

struct MergeOptions {
  std::vector<std::filesystem::path> folders;
  std::string out;  // empty: the first folder
  bool quiet{false};
};

int merge(const MergeOptions& options) {
  return guarded_exit_code([&]() -> int {
    std::optional<SweepManifest> manifest;
    std::map<std::uint64_t, std::string> rows;
    for (const std::filesystem::path& dir : options.folders) {
      const std::optional<SweepManifest> m = read_manifest(dir);
      if (!m) throw InputError(dir.string() + ": not a sweep output folder (no sweep.manifest)");
      if (!manifest) {
        manifest = m;
      } else if (!(*m == *manifest)) {
        throw InputError(dir.string() + ": holds another sweep than " +
                         options.folders.front().string() + " (got sweep " + m->name + ")");
      }
      RunRows found = read_run_rows(dir, *manifest);
      if (!found.rejected.empty()) {
        throw InputError(found.rejected.front() +
                         (found.rejected.size() > 1
                              ? " (and " + std::to_string(found.rejected.size() - 1) + " more)"
                              : std::string()) +
                         "; rerun its sweep command to redo the run");
      }
      for (auto& [index, row] : found.rows) {
        const auto [at, inserted] = rows.emplace(index, row);
        if (!inserted && at->second != row) {
          throw InputError(dir.string() + ": run " + std::to_string(index) +
                           ": its row differs from another folder's (got " +
                           row.substr(0, row.size() - 1) + ")");
        }
      }
    }
    if (rows.size() != manifest->runs) {
      std::string missing;
      int shown = 0;
      for (std::uint64_t i = 0; i < manifest->runs && shown < 10; ++i) {
        if (rows.count(i) == 0) {
          missing += (shown++ == 0 ? "" : ", ") + std::to_string(i);
        }
      }
      throw InputError(options.folders.front().string() + ": " +
                       std::to_string(manifest->runs - rows.size()) + " of " +
                       std::to_string(manifest->runs) +
                       " runs have no row; rerun their shards (got none for runs " + missing +
                       (manifest->runs - rows.size() > 10 ? ", ..." : "") + ")");
    }
    const std::filesystem::path out =
        options.out.empty() ? options.folders.front() : std::filesystem::path(options.out);
    create_output_folder(out);
    // Never over another sweep's table.
    if (const std::optional<SweepManifest> there = read_manifest(out);
        there && !(*there == *manifest)) {
      throw InputError(out.string() + ": holds the results of another sweep (" + there->name +
                       "); choose another --out");
    }
    const std::filesystem::path table = out / "results.csv";
    write_results_table(table, manifest->header, rows);
    if (!options.quiet) {
      std::printf("wmrsim: merge %s: %zu runs from %zu folders, wrote %s\n", manifest->name.c_str(),
                  rows.size(), options.folders.size(), table.string().c_str());
    }
    return kExitOk;
  });
}

}  // namespace

void add_merge_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* cmd =
      app.add_subcommand("merge", "Join the shard folders of a sweep into one results.csv");
  cmd->add_option("folders", options->folders, "Sweep output folders (one per shard, or shared)")
      ->required();
  cmd->add_option("--out", options->out, "Folder for results.csv (default: the first folder)");
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  cmd->final_callback([options, &exit_code] { exit_code = merge(*options); });
}

}  // namespace wmr
