#include "tools/cli/plot_script.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <system_error>

#include "tools/cli/executable_directory.h"

extern char** environ;

namespace wmr {
namespace {

// Debian's interpreter, not PATH's: only it is sure to see python3-matplotlib.
constexpr const char* kDefaultPython = "/usr/bin/python3";

std::string from_environment(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

// Runs `python script args...`, returns normally when it exits 0. The script's
// stderr is captured so that its one-line error becomes the exception's message.
void run_plot_script(const std::vector<std::string>& args) {
  const std::string python = from_environment("WMRSIM_PYTHON", kDefaultPython);
  const std::string script = plot_script_path().string();
  std::vector<std::string> words{python, script};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw PlotError(std::string("cannot create a pipe: ") + strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawned != 0) {
    close(pipe_fds[0]);
    throw PlotError("cannot start " + python + " (" + strerror(spawned) +
                    "); plots need Debian's python3-matplotlib (tools/setup installs it)");
  }
  std::string errors;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0) {
      errors.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;

  // The script's own line is "wmrsim: error: ..."; keep only what follows it.
  while (!errors.empty() && (errors.back() == '\n' || errors.back() == '\r')) errors.pop_back();
  const std::size_t last_line = errors.rfind('\n');
  std::string message = last_line == std::string::npos ? errors : errors.substr(last_line + 1);
  for (const char* prefix : {"wmrsim: error: ", "wmrsim: internal error: "}) {
    if (message.rfind(prefix, 0) == 0) message.erase(0, std::strlen(prefix));
  }
  if (message.empty()) {
    message = script + " " +
              (WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                 : std::string("was killed by a signal"));
  }
  if (message.find("No module named 'matplotlib'") != std::string::npos) {
    message += " (install Debian's python3-matplotlib: tools/setup does)";
  }
  throw PlotError("plots: " + message);
}

}  // namespace

std::filesystem::path plot_script_path() {
  if (const char* chosen = std::getenv("WMRSIM_PLOT_SCRIPT"); chosen != nullptr && *chosen) {
    return chosen;
  }
  std::error_code ec;
  std::string looked;
  if (const std::optional<std::filesystem::path> bin = executable_directory()) {
    const std::filesystem::path installed =
        (*bin / WMRSIM_PLOTS_FROM_BINARY / "plot_run.py").lexically_normal();
    if (std::filesystem::is_regular_file(installed, ec)) return installed;
    looked = installed.string() + " nor ";
  }
  const std::filesystem::path source =
      std::filesystem::path(WMRSIM_PLOTS_SOURCE_DIR) / "plot_run.py";
  if (std::filesystem::is_regular_file(source, ec)) return source;
  throw PlotError("plots: no plot script: neither " + looked + source.string() +
                  " exists (cmake --install puts it beside bin/; WMRSIM_PLOT_SCRIPT names "
                  "another)");
}

void write_run_plots(const std::filesystem::path& run_dir) {
  run_plot_script({"run", run_dir.string()});
}

void write_comparison_plots(
    const std::filesystem::path& out_dir,
    const std::vector<std::pair<std::string, std::filesystem::path>>& runs) {
  std::vector<std::string> args{"compare", out_dir.string()};
  for (const auto& [label, dir] : runs) args.push_back(label + "=" + dir.string());
  run_plot_script(args);
}

const std::vector<std::string>& run_plot_names() {
  // Keep in step with RUN_PLOTS in tools/plots/plot_run.py.
  static const std::vector<std::string> names{
      "trajectory.png",       "pose_error.png", "linear_velocity.png", "angular_velocity.png",
      "sliding_surfaces.png", "slip.png",       "motor_currents.png"};
  return names;
}

}  // namespace wmr
