#include "tools/report/metric_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "tools/report/metric_direction.h"

namespace wmr {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

MetricChange judge(const std::string& metric, double baseline, double current, double same_within) {
  MetricChange change{metric, baseline, current, 0.0, MetricVerdict::kSame};
  const MetricJudgement judgement = metric_judgement(metric);
  const bool finite_before = std::isfinite(baseline);
  const bool finite_now = std::isfinite(current);
  double worse_sign = 0.0;  // +1: current is worse, -1: better
  if (!finite_before && !finite_now) return change;
  if (finite_before && finite_now) {
    const double delta = current - baseline;
    if (std::abs(delta) <= std::max(same_within * std::abs(baseline), judgement.absolute_floor)) {
      return change;
    }
    change.relative_change =
        baseline == 0.0 ? std::copysign(kInf, delta) : delta / std::abs(baseline);
    worse_sign = delta > 0.0 ? 1.0 : -1.0;
  } else {
    // A value that turned NaN or inf is worse whatever the metric's direction.
    change.relative_change = finite_now ? -kInf : kInf;
    worse_sign = finite_now ? -1.0 : 1.0;
  }
  if (judgement.direction == MetricDirection::kNeutral) {
    change.verdict = MetricVerdict::kChanged;
  } else {
    change.verdict = worse_sign > 0.0 ? MetricVerdict::kWorse : MetricVerdict::kBetter;
  }
  return change;
}

}  // namespace

const char* to_string(MetricVerdict verdict) {
  switch (verdict) {
    case MetricVerdict::kBetter:
      return "better";
    case MetricVerdict::kSame:
      return "same";
    case MetricVerdict::kWorse:
      return "worse";
    case MetricVerdict::kChanged:
      return "changed";
    case MetricVerdict::kNew:
      return "new";
    case MetricVerdict::kMissing:
      return "missing";
  }
  return "?";
}

std::vector<MetricChange> compare_metrics(const MetricTable& baseline, const MetricTable& current,
                                          double same_within) {
  const auto find = [](const MetricTable& table, const std::string& name) {
    return std::find_if(table.begin(), table.end(), [&](const auto& e) { return e.first == name; });
  };
  std::vector<MetricChange> changes;
  for (const auto& [name, value] : current) {
    const auto before = find(baseline, name);
    if (before == baseline.end()) {
      changes.push_back({name, std::nullopt, value, kNaN, MetricVerdict::kNew});
    } else {
      changes.push_back(judge(name, before->second, value, same_within));
    }
  }
  for (const auto& [name, value] : baseline) {
    if (find(current, name) == current.end()) {
      changes.push_back({name, value, std::nullopt, kNaN, MetricVerdict::kMissing});
    }
  }
  return changes;
}

bool is_regression(const MetricChange& change, double fail_beyond) {
  if (change.verdict != MetricVerdict::kWorse ||
      !(std::abs(change.relative_change) > fail_beyond)) {
    return false;
  }
  // A value that turned non-finite is a regression whatever its size.
  if (!std::isfinite(*change.baseline) || !std::isfinite(*change.current)) return true;
  return std::abs(*change.current - *change.baseline) >=
         metric_judgement(change.metric).regression_floor;
}

std::string change_text(const MetricChange& change) {
  if (std::isnan(change.relative_change)) return "n/a";
  if (std::isinf(change.relative_change)) {
    if (change.baseline && std::isfinite(*change.baseline) && change.current &&
        std::isfinite(*change.current)) {
      return "from 0";
    }
    return change.current && std::isfinite(*change.current) ? "finite again" : "not finite";
  }
  if (change.relative_change == 0.0) return "0 %";
  const double percent = 100.0 * change.relative_change;
  char text[32];
  std::snprintf(text, sizeof text, std::abs(percent) >= 100.0 ? "%+.0f %%" : "%+.3g %%", percent);
  return text;
}

}  // namespace wmr
