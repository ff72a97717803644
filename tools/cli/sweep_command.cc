#include "tools/cli/sweep_command.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "sim/execution/run_execution.h"
#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/io/output_folder.h"
#include "sim/run/expectations.h"
#include "sim/run/run_status.h"
#include "sim/run/simulation.h"
#include "sim/scenario/sweep_loader.h"
#include "sim/scenario/sweep_results.h"
#include "tools/cli/available_cpus.h"
#include "tools/cli/command_guard.h"
#include "tools/cli/set_option.h"
#include "tools/cli/shard_selection.h"
#include "tools/cli/stop_on_signal.h"
#include "tools/cli/sweep_progress.h"
#include "tools/report/sweep_report_html.h"

namespace wmr {
namespace {

struct SweepOptions {
  std::filesystem::path sweep;
  std::string out;    // empty: out/<sweep name>
  std::string shard;  // empty: from the environment, else the whole sweep
  std::optional<std::uint64_t> shard_count;
  int jobs{0};  // 0: one per CPU this process may use
  bool keep_logs{false};
  bool quiet{false};
  double run_timeout{0.0};            // [s] wall time one run may take; 0: no limit
  std::vector<std::string> settings;  // --set KEY=VALUE over the base, in order
};

// Worker exit codes: how a run ended, read by the parent for the progress counts.
constexpr int kWorkerOk = 0;
constexpr int kWorkerFailed = 1;       // diverged or error: a row was written (the parent
                                       // reads which from the rows)
constexpr int kWorkerInterrupted = 2;  // stopped by a signal: no row, rerun to finish
constexpr int kWorkerNoRow = 3;        // the row could not be written

/// Runs one scenario in a forked worker and writes its row; returns the worker's exit
/// code. Never throws: a run that fails is a row with status "error".
int run_in_worker(const Sweep& sweep, const SweepRun& run, const std::filesystem::path& out,
                  const SweepManifest& manifest, bool keep_logs, const std::atomic<bool>* stop) {
  RunStatus status = RunStatus::kError;
  std::optional<Metrics> metrics;
  try {
    // Without --keep-logs, metrics only: no log.csv or summary.json per run, which at
    // 1000s of runs would cost more disk and time than the table they feed.
    std::filesystem::path folder;
    if (keep_logs) {
      char name[32];
      std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(run.index));
      folder = out / "runs" / name;
    }
    const RunOutcome outcome = execute_run(run_scenario(sweep, run), folder, {}, stop);
    if (outcome.result.status == RunStatus::kInterrupted) return kWorkerInterrupted;
    status = outcome.result.status;
    metrics = outcome.metrics;
  } catch (const std::exception& e) {
    std::fputc('\n', stderr);
    print_error("run " + std::to_string(run.index) + ": " + e.what());
  }
  try {
    write_run_row(out, run.index, results_row(run, metrics, status), manifest);
  } catch (const std::exception& e) {
    std::fputc('\n', stderr);
    print_error("run " + std::to_string(run.index) + ": " + e.what());
    return kWorkerNoRow;
  }
  return facts_of(status).junit != JunitKind::kError ? kWorkerOk : kWorkerFailed;
}

/// Runs `pending` on up to `jobs` forked workers, one fork per run: each worker gets
/// the parent's validated scenario by copy-on-write and a fresh Bullet world, a crash
/// takes down one run only, and fork costs well under a millisecond against runs of a
/// tenth of a second and more. Returns false when a signal stopped the sweep.
bool run_pending(const Sweep& sweep, const SweepManifest& manifest,
                 const std::vector<std::size_t>& pending, const std::filesystem::path& out,
                 int jobs, bool keep_logs, double run_timeout, SweepProgress& progress,
                 const std::atomic<bool>* stop, bool& any_no_row) {
  // SIGCHLD stays blocked in the parent and is waited for with a timeout, so that the
  // loop also wakes for the stop flag and the progress clock.
  sigset_t child_signal, previous_mask;
  sigemptyset(&child_signal);
  sigaddset(&child_signal, SIGCHLD);
  sigprocmask(SIG_BLOCK, &child_signal, &previous_mask);
  const pid_t parent = ::getpid();
  struct Worker {
    std::size_t run;  // position in sweep.runs
    std::chrono::steady_clock::time_point started;
    bool timed_out{false};
  };
  std::map<pid_t, Worker> active;
  std::size_t next = 0;
  bool launch_failed = false;
  while (true) {
    while (!stop->load() && !launch_failed && next < pending.size() &&
           active.size() < static_cast<std::size_t>(jobs)) {
      std::fflush(nullptr);  // no buffered output duplicated into the worker
      const pid_t pid = ::fork();
      if (pid < 0) {
        std::perror("wmrsim: fork");
        launch_failed = true;
        break;
      }
      if (pid == 0) {
        // Die with the parent: a killed sweep leaves no orphan racing its rerun.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(kWorkerInterrupted);
        sigprocmask(SIG_SETMASK, &previous_mask, nullptr);
        ::_exit(run_in_worker(sweep, sweep.runs[pending[next]], out, manifest, keep_logs, stop));
      }
      active.emplace(pid, Worker{pending[next], std::chrono::steady_clock::now()});
      ++next;
    }
    if (active.empty()) break;
    if (stop->load()) {
      for (const auto& [pid, worker] : active) ::kill(pid, SIGTERM);
    }
    if (run_timeout > 0.0) {
      const auto now = std::chrono::steady_clock::now();
      for (auto& [pid, worker] : active) {
        if (worker.timed_out ||
            std::chrono::duration<double>(now - worker.started).count() <= run_timeout) {
          continue;
        }
        std::fprintf(stderr, "\nwmrsim: error: run %llu: took more than --run-timeout %g s\n",
                     static_cast<unsigned long long>(sweep.runs[worker.run].index), run_timeout);
        worker.timed_out = true;
        ::kill(pid, SIGKILL);
      }
    }
    const timespec timeout{0, 200'000'000};
    sigtimedwait(&child_signal, nullptr, &timeout);
    int status = 0;
    pid_t pid = 0;
    while ((pid = ::waitpid(-1, &status, WNOHANG | WUNTRACED)) > 0) {
      const auto found = active.find(pid);
      if (found == active.end()) continue;
      const SweepRun& run = sweep.runs[found->second.run];
      if (WIFSTOPPED(status)) {
        // Stopped from outside (SIGSTOP): a stopped worker would stall the sweep for good.
        std::fprintf(stderr, "\nwmrsim: warning: run %llu: worker stopped by signal %d; resumed\n",
                     static_cast<unsigned long long>(run.index), WSTOPSIG(status));
        ::kill(pid, SIGCONT);
        continue;
      }
      const bool timed_out = found->second.timed_out;
      active.erase(found);
      bool ended_without_row = false;  // then its row is written here (crashed or error)
      if (WIFEXITED(status)) {
        const int code = WEXITSTATUS(status);
        if ((code == kWorkerOk || code == kWorkerFailed) && has_run_row(out, run.index)) {
          progress.run_finished(code == kWorkerFailed);
        } else if (code == kWorkerNoRow) {
          any_no_row = true;
        } else if (code != kWorkerInterrupted) {
          // A plugin that calls exit() ends the worker before its row: the run is over, and
          // crashed, or the sweep would wait for its row forever.
          std::fprintf(stderr,
                       "\nwmrsim: error: run %llu: worker exited with code %d without "
                       "writing its row\n",
                       static_cast<unsigned long long>(run.index), code);
          ended_without_row = true;
        }
      } else if (WIFSIGNALED(status)) {
        const int signal = WTERMSIG(status);
        // Killed from outside (or by us on a stop): not a result, the rerun does it again.
        if (!timed_out && (signal == SIGKILL || signal == SIGTERM || signal == SIGINT)) continue;
        if (!timed_out) {
          std::fprintf(stderr, "\nwmrsim: error: run %llu: worker died of signal %d\n",
                       static_cast<unsigned long long>(run.index), signal);
        }
        ended_without_row = true;
      }
      if (!ended_without_row) continue;
      try {
        write_run_row(
            out, run.index,
            results_row(run, std::nullopt, timed_out ? RunStatus::kError : RunStatus::kCrashed),
            manifest);
        progress.run_finished(true);
      } catch (const std::exception& e) {
        print_error(e.what());
        any_no_row = true;
      }
    }
    progress.tick();
  }
  sigprocmask(SIG_SETMASK, &previous_mask, nullptr);
  return !stop->load() && !launch_failed;
}

int sweep(const SweepOptions& options) {
  return guarded_exit_code([&]() -> int {
    const Shard shard = select_shard(options.shard, options.shard_count, [](const char* name) {
      return static_cast<const char*>(std::getenv(name));
    });
    if (options.jobs < 0)
      throw InputError("--jobs: must be >= 1 (got " + std::to_string(options.jobs) + ")");
    const int jobs = options.jobs == 0 ? available_cpus() : options.jobs;
    SweepLoadOptions load_options;
    load_options.base_overrides = overrides_of(options.settings);
    load_options.override_label = kSetOptionLabel;
    const Sweep sweep = load_sweep(options.sweep, load_options);
    const std::filesystem::path out = options.out.empty()
                                          ? std::filesystem::path("out") / sweep.name
                                          : std::filesystem::path(options.out);
    const SweepManifest manifest = manifest_of(sweep);
    // Shards may share a folder; two writers of one shard may not.
    const OutputFolderLock lock(out, ".wmrsim-shard-" + std::to_string(shard.index) + "-of-" +
                                         std::to_string(shard.count) + ".lock");
    prepare_sweep_folder(out, manifest);

    std::map<std::uint64_t, std::string> finished = read_run_rows(out, manifest).rows;
    std::vector<std::size_t> pending;
    std::uint64_t owned = 0, resumed = 0;
    for (std::size_t i = 0; i < sweep.runs.size(); ++i) {
      if (!shard.owns(sweep.runs[i].index)) continue;
      ++owned;
      // A crashed run is tried again: its worker may have been killed from outside.
      const auto done = finished.find(sweep.runs[i].index);
      if (done != finished.end() && row_status(done->second) != RunStatus::kCrashed) {
        ++resumed;
      } else {
        pending.push_back(i);
      }
    }
    std::string label = sweep.name;
    if (shard.count > 1) {
      label += " shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count);
    }
    bool any_no_row = false;
    bool complete = false;
    {
      SweepProgress progress(label, owned, resumed, options.quiet ? nullptr : stderr);
      StopOnSignal stop;
      complete = run_pending(sweep, manifest, pending, out, jobs, options.keep_logs,
                             options.run_timeout, progress, stop.flag(), any_no_row);
      progress.finish();
    }

    finished = read_run_rows(out, manifest).rows;
    std::map<std::uint64_t, std::string> mine;
    bool any_error = false, any_diverged = false;
    for (const auto& [index, row] : finished) {
      if (!shard.owns(index) || index >= sweep.runs.size()) continue;
      mine.emplace(index, row);
      const RunStatus status = row_status(row);
      any_error = any_error || status == RunStatus::kError || status == RunStatus::kCrashed;
      any_diverged = any_diverged || exit_code_for(status) == kExitDiverged;
    }
    if (mine.size() != owned) {
      std::fprintf(stderr,
                   "wmrsim: sweep %s: stopped with %zu of %llu runs done; run the same command "
                   "again to resume\n",
                   label.c_str(), mine.size(), static_cast<unsigned long long>(owned));
      return complete ? kExitInternalError : kExitInterrupted;
    }
    const std::filesystem::path table =
        out / (shard.count == 1 ? std::string("results.csv")
                                : "results-shard-" + std::to_string(shard.index) + "-of-" +
                                      std::to_string(shard.count) + ".csv");
    write_results_table(table, manifest.header, mine);
    // A shard's page would show a fraction of the grid; merge's table is the whole one.
    if (shard.count == 1) {
      write_file_atomically(out / "index.html",
                            sweep_report_html(sweep.name, manifest.header, mine));
    }
    if (!options.quiet) {
      std::printf("wmrsim: sweep %s: %zu runs, wrote %s\n", label.c_str(), mine.size(),
                  table.string().c_str());
    }
    // As run and check: 4 for a run that errored or crashed (or a row that could not be
    // written), else 3 for a divergence or a lost path, else 0.
    if (any_error || any_no_row) return kExitInternalError;
    return any_diverged ? kExitDiverged : kExitOk;
  });
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a parameter sweep or Monte Carlo study in parallel and write results.csv");
  cmd->add_option("sweep", options->sweep, "Sweep YAML file")->required();
  cmd->add_option("--out", options->out, "Output folder (default: out/<sweep name>)");
  cmd->add_option("--jobs,-j", options->jobs,
                  "Parallel workers (default: the CPUs this process may use)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--shard", options->shard,
                  "Run shard I of N (runs with index % N == I); default from "
                  "SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX, else the whole sweep");
  cmd->add_option("--shard-count", options->shard_count,
                  "Shard count with JOB_COMPLETION_INDEX (else WMRSIM_SHARD_COUNT)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100000}));
  cmd->add_flag("--keep-logs", options->keep_logs,
                "Also write each run's log.csv and summary.json under runs/<index>/");
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  add_set_option(*cmd, options->settings);
  cmd->add_option("--run-timeout", options->run_timeout,
                  "Seconds of wall time one run may take before it is killed and recorded as "
                  "error (default: no limit)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->final_callback([options, &exit_code] { exit_code = sweep(*options); });
}

}  // namespace wmr
