#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace wmr {

/// Which part of a sweep one process runs: the runs whose index % count == index.
/// Round-robin rather than blocks, so that cost gradients across a grid (slow runs at
/// one corner) spread evenly over the shards.
struct Shard {
  std::uint64_t index{0};  // 0 <= index < count
  std::uint64_t count{1};  // >= 1

  bool owns(std::uint64_t run_index) const { return run_index % count == index; }
};

/// Looks up an environment variable; nullptr when unset (std::getenv by default).
using EnvironmentLookup = std::function<const char*(const char*)>;

/// The shard of this process, first found of:
///   1. `option` "I/N" (--shard), 0 <= I < N;
///   2. SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN (0 when unset) of
///      SLURM_ARRAY_TASK_COUNT (a Slurm job array with a contiguous index range);
///   3. JOB_COMPLETION_INDEX (a Kubernetes Indexed Job) of `count_option`
///      (--shard-count) or WMRSIM_SHARD_COUNT;
///   4. 0/1: the whole sweep.
/// Throws InputError naming the option or variable when a value is malformed or out
/// of range, or when a count is missing.
Shard select_shard(const std::string& option, std::optional<std::uint64_t> count_option,
                   const EnvironmentLookup& environment);

}  // namespace wmr
