#pragma once

#include <filesystem>
#include <memory>

#include "sim/io/atomic_file.h"
#include "sim/run/step_record.h"

namespace wmr {

enum class LogRate { kControl, kPhysics };

struct LogConfig {
  LogRate rate{LogRate::kControl};  // one row per control period, or per physics step
};

/// Rows a run of `duration` writes at `rate`: one per physics step (`dt`) or control
/// period (`period`), plus the first and final records [-].
double log_rows(double duration, double dt, double period, LogRate rate);

/// About how many bytes a log of `rows` rows takes: 16 bytes a value (the shortest
/// decimals of a run's values and their commas average 15-17; measured about 700 bytes
/// a row of kLogColumns columns) [bytes].
double estimated_log_bytes(double rows);

/// Streams log.csv (tools/cli/README.md, "run"): a header, then one row per
/// control period (LogRate::kControl) or per physics step (kPhysics), and always the
/// final record. SI units, radians, headings wrapped to (-pi, pi]. Numbers are
/// written in their shortest exact decimal form, so a rerun gives identical bytes.
/// A failed write (a full disk) throws OutputError from the step that hit it, so a run
/// whose log cannot be kept stops there instead of computing on for nothing.
class LogWriter final : public RunObserver {
 public:
  /// Opens the temporary file; `commit()` moves it to `path`.
  LogWriter(const std::filesystem::path& path, LogRate rate);

  void on_step(const StepRecord& record) override;
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
  LogRate rate_;
};

}  // namespace wmr
