// The outputs' sections: the log, rendering, metric settings and the expected metric
// bounds.

#include <algorithm>
#include <optional>

#include "sim/run/metrics.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_schema_keys.h"

namespace wmr {

using scenario_schema_detail::joined;

namespace scenario_schema_detail {

std::vector<MetricExpectation> read_expect(const YAML::Node& node, const std::string& path,
                                           const std::filesystem::path& file) {
  YamlMap map(node, path, file);
  std::vector<MetricExpectation> out;
  const auto& names = metric_names();
  for (const auto& entry : node) {
    const std::string metric = entry.first.Scalar();
    const std::string metric_path = map.path_of(metric);
    if (std::find(names.begin(), names.end(), metric) == names.end()) {
      throw_at(file, entry.first, metric_path, "unknown metric, expected one of " + joined(names));
    }
    map.optional(metric);
    YamlMap bounds(entry.second, metric_path, file);
    MetricExpectation e{metric, std::nullopt, std::nullopt};
    if (auto max = bounds.optional("max")) {
      e.max = as_finite_number(file, *max, metric_path + ".max");
    }
    if (auto min = bounds.optional("min")) {
      e.min = as_finite_number(file, *min, metric_path + ".min");
    }
    bounds.finish();
    if (!e.max && !e.min) {
      throw_at(file, entry.second, metric_path, "expected {max: X} and/or {min: Y}");
    }
    if (e.max && e.min && *e.min > *e.max) {
      throw_at(file, entry.second, metric_path, "min must not exceed max");
    }
    out.push_back(e);
  }
  map.finish();
  return out;
}

}  // namespace scenario_schema_detail

const StructSchema<LogConfig>& log_schema() {
  static const auto schema =
      StructSchema<LogConfig>("log", "what log.csv holds")
          .choice("rate", &LogConfig::rate, {"control", "physics"},
                  "one row per control period or per physics step (and always the last)");
  return schema;
}

const StructSchema<RenderConfig>& render_schema() {
  using R = RenderConfig;
  static const auto schema =
      StructSchema<R>("render", "frames and video, made with --frames or --video")
          .integer("width", &R::width, 16, 8192, "px", "frame width")
          .integer("height", &R::height, 16, 8192, "px", "frame height")
          .number("fps", &R::fps, Bound::kPositive, "1/s", "frames per simulated second")
          .choice("camera", &R::camera, {"follow", "top", "fixed"},
                  "behind the robot, above the whole path, or at camera_position")
          .numbers<3>("camera_position", &R::camera_position, "m", "the fixed camera's eye")
          .numbers<3>("camera_target", &R::camera_target, "m", "the fixed camera's target");
  return schema;
}

const StructSchema<MetricsConfig>& metrics_schema() {
  static const auto schema =
      StructSchema<MetricsConfig>("metrics", "how summary metrics are measured")
          .number("settling_tolerance", &MetricsConfig::settling_tolerance, Bound::kPositive, "m",
                  "position error that counts as settled (settling_time_s)");
  return schema;
}

SectionDoc expect_section_doc() {
  return {"expect",
          "",
          "a map from a metric name (" + joined(metric_names()) +
              ") to its bounds; a run that misses one ends threshold_missed (exit 1)",
          {KeyDoc{"max", "number", "", "none", "", "the metric must be <= max"},
           KeyDoc{"min", "number", "", "none", "min <= max", "the metric must be >= min"}}};
}

}  // namespace wmr
