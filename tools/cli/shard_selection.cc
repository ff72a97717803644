#include "tools/cli/shard_selection.h"

#include <charconv>

#include "sim/io/input_error.h"

namespace wmr {
namespace {

std::uint64_t parse_count(const std::string& text, const std::string& what) {
  std::uint64_t value = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    throw InputError(what + ": expected a non-negative integer (got " +
                     (text.empty() ? std::string("an empty string") : text) + ")");
  }
  return value;
}

Shard checked(std::uint64_t index, std::uint64_t count, const std::string& what) {
  if (count < 1 || index >= count) {
    throw InputError(what + ": shard index must be in [0, count) and count >= 1 (got " +
                     std::to_string(index) + "/" + std::to_string(count) + ")");
  }
  return {index, count};
}

}  // namespace

Shard select_shard(const std::string& option, std::optional<std::uint64_t> count_option,
                   const EnvironmentLookup& environment) {
  if (!option.empty()) {
    const std::size_t slash = option.find('/');
    if (slash == std::string::npos) {
      throw InputError("--shard: expected I/N, e.g. 0/4 (got " + option + ")");
    }
    return checked(parse_count(option.substr(0, slash), "--shard"),
                   parse_count(option.substr(slash + 1), "--shard"), "--shard");
  }
  if (const char* id = environment("SLURM_ARRAY_TASK_ID")) {
    const char* count = environment("SLURM_ARRAY_TASK_COUNT");
    if (count == nullptr) {
      throw InputError("SLURM_ARRAY_TASK_COUNT: missing next to SLURM_ARRAY_TASK_ID (got " +
                       std::string(id) + ")");
    }
    const std::uint64_t task = parse_count(id, "SLURM_ARRAY_TASK_ID");
    const char* min_text = environment("SLURM_ARRAY_TASK_MIN");
    const std::uint64_t min = min_text ? parse_count(min_text, "SLURM_ARRAY_TASK_MIN") : 0;
    if (task < min) {
      throw InputError("SLURM_ARRAY_TASK_ID: below SLURM_ARRAY_TASK_MIN (got " +
                       std::to_string(task) + " < " + std::to_string(min) + ")");
    }
    return checked(task - min, parse_count(count, "SLURM_ARRAY_TASK_COUNT"), "SLURM_ARRAY_TASK_ID");
  }
  if (const char* index = environment("JOB_COMPLETION_INDEX")) {
    std::optional<std::uint64_t> count = count_option;
    if (!count) {
      const char* count_text = environment("WMRSIM_SHARD_COUNT");
      if (count_text == nullptr) {
        throw InputError(
            "JOB_COMPLETION_INDEX: needs the shard count from --shard-count or "
            "WMRSIM_SHARD_COUNT (got index " +
            std::string(index) + " and no count)");
      }
      count = parse_count(count_text, "WMRSIM_SHARD_COUNT");
    }
    return checked(parse_count(index, "JOB_COMPLETION_INDEX"), *count, "JOB_COMPLETION_INDEX");
  }
  if (count_option) {
    throw InputError("--shard-count: only applies with JOB_COMPLETION_INDEX set (got " +
                     std::to_string(*count_option) + " and no index); use --shard I/N");
  }
  return {};
}

}  // namespace wmr
