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

/// Streams log.csv (README "What a run writes"): a header, then one row per
/// control period (LogRate::kControl) or per physics step (kPhysics), and always the
/// final record. SI units, radians, headings wrapped to (-pi, pi]. Numbers are
/// written in their shortest exact decimal form, so a rerun gives identical bytes.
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
