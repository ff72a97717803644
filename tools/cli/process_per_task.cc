#include "tools/cli/process_per_task.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <optional>
#include <vector>

#include "tools/cli/command_guard.h"

namespace wmr {
namespace {

// The most bytes a task's result may have: far above any check result (kilobytes), so
// that a task gone wrong cannot make the parent hold gigabytes.
constexpr std::uint64_t kMaxResultBytes = std::uint64_t{256} << 20;

// One captured stream of a task: what was kept and how much more there was.
struct Capture {
  int fd{-1};  // the parent's read end; -1 once at its end
  std::string kept;
  std::uint64_t dropped{0};
  std::uint64_t limit{kMaxCapturedOutput};

  // Reads what is there without blocking; closes the end at EOF or on an error.
  void drain() {
    char buffer[65536];
    while (fd >= 0) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n > 0) {
        const std::size_t room = kept.size() < limit ? limit - kept.size() : 0;
        const std::size_t take = std::min<std::size_t>(room, static_cast<std::size_t>(n));
        kept.append(buffer, take);
        dropped += static_cast<std::uint64_t>(n) - take;
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
      ::close(fd);  // EOF, or an error that no later read would mend
      fd = -1;
    }
  }
  std::string text() const {
    if (dropped == 0) return kept;
    return kept + "\n[" + std::to_string(dropped) + " more bytes not shown]\n";
  }
};

struct Running {
  std::size_t task{0};
  std::chrono::steady_clock::time_point started;
  Capture out, err, result;
};

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// In the forked child: runs the task, writes its length-prefixed result, never returns.
[[noreturn]] void run_in_child(std::size_t index, pid_t parent, int out_fd, int err_fd,
                               int result_fd, const std::function<std::string(std::size_t)>& task) {
  // Die with the parent: a killed check leaves no orphan writing into its folders.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  ::dup2(out_fd, STDOUT_FILENO);
  ::dup2(err_fd, STDERR_FILENO);
  ::close(out_fd);
  ::close(err_fd);
  std::string bytes;
  bool done = false;
  try {
    bytes = task(index);
    done = true;
  } catch (const std::exception& e) {
    print_error(e.what());
  } catch (...) {
    std::fprintf(stderr, "wmrsim: error: a task threw something that is no std::exception\n");
  }
  std::fflush(stdout);
  std::fflush(stderr);
  if (done) {
    const std::uint64_t size = bytes.size();
    char header[sizeof size];
    std::memcpy(header, &size, sizeof size);
    if (!write_all(result_fd, header, sizeof header) ||
        !write_all(result_fd, bytes.data(), bytes.size())) {
      ::_exit(1);
    }
  }
  ::_exit(0);
}

std::string ending_of(int status) {
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    return "died of signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  }
  if (WIFEXITED(status)) {
    return "exited with code " + std::to_string(WEXITSTATUS(status)) +
           " before reporting its result";
  }
  return "ended without reporting its result";
}

TaskProcessResult finish(Running& r, int status) {
  for (Capture* c : {&r.out, &r.err, &r.result}) {
    // Whatever is still buffered in the pipes; a grandchild may hold a write end open, so
    // no read may block here.
    c->drain();
    if (c->fd >= 0) ::close(c->fd);
    c->fd = -1;
  }
  TaskProcessResult result;
  result.out = r.out.text();
  result.err = r.err.text();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
  std::uint64_t size = 0;
  const std::string& framed = r.result.kept;
  if (r.result.dropped == 0 && framed.size() >= sizeof size) {
    std::memcpy(&size, framed.data(), sizeof size);
    if (framed.size() - sizeof size == size) {
      result.reported = true;
      result.bytes = framed.substr(sizeof size);
      return result;
    }
  }
  result.ending = ending_of(status);
  return result;
}

int open_pipe(int ends[2]) {
  if (::pipe2(ends, O_CLOEXEC) != 0) return -1;
  ::fcntl(ends[0], F_SETFL, ::fcntl(ends[0], F_GETFL) | O_NONBLOCK);
  return 0;
}

}  // namespace

std::size_t run_each_in_own_process(
    std::size_t count, int jobs, const std::atomic<bool>* stop,
    const std::function<std::string(std::size_t)>& task,
    const std::function<void(std::size_t, TaskProcessResult&&)>& on_result) {
  const pid_t parent = ::getpid();
  std::map<pid_t, Running> running;
  std::vector<std::optional<TaskProcessResult>> results(count);
  std::size_t next = 0, handed = 0;
  bool launch_failed = false, stop_sent = false;
  const auto hand_over_in_order = [&] {
    while (handed < count && results[handed]) {
      on_result(handed, std::move(*results[handed]));
      results[handed].reset();
      ++handed;
    }
  };
  while (true) {
    while (!stop->load() && !launch_failed && next < count &&
           running.size() < static_cast<std::size_t>(jobs)) {
      int out[2], err[2], result[2];
      if (open_pipe(out) != 0 || open_pipe(err) != 0 || open_pipe(result) != 0) {
        std::perror("wmrsim: pipe");
        launch_failed = true;
        break;
      }
      std::fflush(nullptr);  // no buffered output duplicated into the child
      const pid_t pid = ::fork();
      if (pid < 0) {
        std::perror("wmrsim: fork");
        launch_failed = true;
        for (int fd : {out[0], out[1], err[0], err[1], result[0], result[1]}) ::close(fd);
        break;
      }
      if (pid == 0) run_in_child(next, parent, out[1], err[1], result[1], task);
      ::close(out[1]);
      ::close(err[1]);
      ::close(result[1]);
      Running& r = running[pid];
      r.task = next++;
      r.started = std::chrono::steady_clock::now();
      r.out.fd = out[0];
      r.err.fd = err[0];
      r.result.fd = result[0];
      r.result.limit = kMaxResultBytes + sizeof(std::uint64_t);
    }
    if (running.empty()) break;
    if (stop->load() && !stop_sent) {
      for (const auto& [pid, r] : running) ::kill(pid, SIGTERM);
      stop_sent = true;
    }
    // Wakes when a task writes or ends (its pipes reach EOF), and at least every 200 ms
    // for the stop flag and for a task whose pipes a grandchild keeps open.
    std::vector<pollfd> fds;
    for (const auto& [pid, r] : running) {
      for (const Capture* c : {&r.out, &r.err, &r.result}) {
        if (c->fd >= 0) fds.push_back({c->fd, POLLIN, 0});
      }
    }
    ::poll(fds.data(), fds.size(), 200);
    for (auto& [pid, r] : running) {
      for (Capture* c : {&r.out, &r.err, &r.result}) c->drain();
    }
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const bool all_closed =
          it->second.out.fd < 0 && it->second.err.fd < 0 && it->second.result.fd < 0;
      // Once its pipes are closed the process is ending: wait for it.
      const pid_t ended = ::waitpid(it->first, &status, all_closed ? 0 : WNOHANG);
      if (ended != it->first) {
        ++it;
        continue;
      }
      results[it->second.task] = finish(it->second, status);
      it = running.erase(it);
    }
    hand_over_in_order();
  }
  return handed;
}

}  // namespace wmr
