#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace wmr {

/// Progress of a sweep on stderr: done/total, failures, rate and ETA. On a terminal a
/// bar redrawn in place (at most 5 times a second); otherwise (a batch job's log) a
/// plain line every 10 % or 30 s, so logs stay short.
class SweepProgress {
 public:
  /// `total` runs in this shard, `already_done` of them finished by an earlier sweep;
  /// `out` null: nothing is printed (--quiet).
  SweepProgress(std::string name, std::uint64_t total, std::uint64_t already_done,
                std::FILE* out = stderr);

  /// A run finished in this sweep; `failed` when it errored, crashed or diverged.
  void run_finished(bool failed);
  /// Redraws when due (call it while waiting, so the ETA keeps moving).
  void tick();
  /// The final line.
  void finish();

 private:
  void draw(bool force);

  std::string name_;
  std::uint64_t total_;
  std::uint64_t resumed_;
  std::uint64_t done_{0};  // in this sweep
  std::uint64_t failed_{0};
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_draw_;
  std::uint64_t last_reported_tenth_{0};
};

}  // namespace wmr
