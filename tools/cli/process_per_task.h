#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

namespace wmr {

/// How one task's process ended, as its parent saw it.
struct TaskProcessResult {
  bool reported{false};   // the task returned and its bytes arrived whole
  std::string bytes;      // what the task returned (empty unless reported)
  std::string out;        // what it wrote to stdout, at most kMaxCapturedOutput bytes kept
  std::string err;        // and to stderr
  std::string ending;     // unless reported: "died of signal 11 (Segmentation fault)", ...
  double wall_time{0.0};  // [s] from fork to the end of its process
};

/// Bytes kept of a task's stdout and of its stderr; the rest is counted, not kept.
inline constexpr std::size_t kMaxCapturedOutput = 1 << 20;

/// Runs task(0) ... task(count - 1), each in a forked process of its own, at most `jobs`
/// at once, and hands each result to on_result in index order as soon as it and every
/// earlier one are in (so the parent's output is the same for any `jobs`). A task that
/// crashes, calls exit() or is killed takes down its own process only: its result is
/// not reported, with how it ended. A task's stdout and stderr are captured and handed
/// over with its result, so that its lines land next to its own. Once `stop` is set no
/// further task starts, running ones get SIGTERM (which a StopOnSignal in them turns into
/// their own stop), and the results that arrived are handed over. Returns how many were.
/// REQUIRES: jobs >= 1; no other thread running in this process (fork).
std::size_t run_each_in_own_process(
    std::size_t count, int jobs, const std::atomic<bool>* stop,
    const std::function<std::string(std::size_t)>& task,
    const std::function<void(std::size_t, TaskProcessResult&&)>& on_result);

}  // namespace wmr
