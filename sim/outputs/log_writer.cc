#include "sim/outputs/log_writer.h"

#include "sim/io/number_text.h"
#include "sim/outputs/log_columns.h"

namespace wmr {

double log_rows(double duration, double dt, double period, LogRate rate) {
  return duration / (rate == LogRate::kPhysics ? dt : period) + 2.0;
}

double estimated_log_bytes(double rows) { return rows * static_cast<double>(kLogColumns) * 16.0; }

LogWriter::LogWriter(const std::filesystem::path& path, LogRate rate) : file_(path), rate_(rate) {
  file_.stream() << log_header() << '\n';
}

void LogWriter::on_step(const StepRecord& r) {
  if (rate_ == LogRate::kControl && !r.control_tick && !r.final) return;
  std::ostream& out = file_.stream();
  bool first = true;
  for (const double value : log_row(r)) {
    if (!first) out.put(',');
    write_shortest(out, value);
    first = false;
  }
  out.put('\n');
  file_.check();
}

}  // namespace wmr
