#pragma once

#include <atomic>
#include <csignal>

namespace wmr {

/// Routes SIGINT and SIGTERM to a flag the run loop polls, for the lifetime of this
/// object, so that an interrupted run still writes its log so far. One at a time.
/// Installed with sigaction without SA_RESTART, so that a system call blocked on a
/// FIFO or a slow device returns (EINTR) instead of keeping the process alive.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  /// True once a signal arrived.
  const std::atomic<bool>* flag() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace wmr
