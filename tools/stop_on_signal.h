#pragma once

#include <atomic>

namespace wmr {

/// Routes SIGINT and SIGTERM to a flag the run loop polls, for the lifetime of this
/// object, so that an interrupted run still writes its log so far. One at a time.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  /// True once a signal arrived.
  const std::atomic<bool>* flag() const;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

}  // namespace wmr
