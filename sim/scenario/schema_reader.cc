#include "sim/scenario/schema_reader.h"

#include <cmath>
#include <memory>
#include <system_error>

#include "sim/io/input_error.h"

namespace wmr {

std::string bound_problem(Bound bound, double value) {
  switch (bound) {
    case Bound::kAny:
      return "";
    case Bound::kPositive:
      return value > 0.0 ? "" : "must be > 0";
    case Bound::kNonNegative:
      return value >= 0.0 ? "" : "must be >= 0";
    case Bound::kNonZero:
      return value != 0.0 ? "" : "must not be 0";
    case Bound::kProbability:
      return value >= 0.0 && value < 1.0 ? "" : "must be in [0, 1)";
  }
  return "";
}

std::string bound_text(Bound bound) {
  switch (bound) {
    case Bound::kAny:
      return "";
    case Bound::kPositive:
      return "> 0";
    case Bound::kNonNegative:
      return ">= 0";
    case Bound::kNonZero:
      return "!= 0";
    case Bound::kProbability:
      return "[0, 1)";
  }
  return "";
}

double read_bounded_number(const std::filesystem::path& file, const YAML::Node& node,
                           const std::string& path, Bound bound) {
  const double value = as_finite_number(file, node, path);
  const std::string problem = bound_problem(bound, value);
  if (!problem.empty()) throw_at(file, node, path, problem);
  return value;
}

ParameterSchema points_parameter(std::string name, std::string unit, std::size_t min_points,
                                 std::string doc) {
  ParameterSchema p{std::move(name), std::move(unit), Bound::kAny, std::nullopt, std::move(doc)};
  p.kind = ParameterKind::kPoints;
  p.min_count = min_points;
  return p;
}

ParameterSchema sample_file_parameter(std::string name, SampleFileLayout layout, std::string doc) {
  ParameterSchema p{std::move(name), "", Bound::kAny, std::nullopt, std::move(doc)};
  p.kind = ParameterKind::kSampleFile;
  p.samples = std::move(layout);
  return p;
}

namespace {

std::vector<Eigen::Vector2d> read_points(const std::filesystem::path& file, const YAML::Node& node,
                                         const std::string& path, std::size_t min_points) {
  const std::string expected =
      "expected a list of at least " + std::to_string(min_points) + " points [x, y]";
  if (!node.IsSequence()) throw_at(file, node, path, expected);
  if (node.size() < min_points) {
    const YAML::Mark mark = node.Mark();
    throw InputError(InputLocation{
        file, mark.is_null() ? 0 : mark.line + 1, mark.is_null() ? 0 : mark.column + 1, path,
        expected, std::to_string(node.size()) + (node.size() == 1 ? " point" : " points")});
  }
  std::vector<Eigen::Vector2d> points;
  // Length of the polygon through the points [m], summed as WaypointTrajectory sums its
  // chord parameters, which must increase strictly from point to point.
  double polygon = 0.0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string entry_path = path + "[" + std::to_string(i) + "]";
    const std::vector<double> v = as_number_list(file, node[i], entry_path, 2);
    points.emplace_back(v[0], v[1]);
    if (i == 0) continue;
    if (points[i] == points[i - 1])
      throw_at(file, node[i], entry_path, "repeats the point before it");
    const double before = polygon;
    polygon += std::hypot(v[0] - points[i - 1].x(), v[1] - points[i - 1].y());
    if (!std::isfinite(polygon)) {
      throw_at(file, node[i], entry_path, "is too far from the points before it to measure");
    }
    if (!(polygon > before)) {
      // A step below the rounding of the length so far: the path would not advance.
      throw_at(file, node[i], entry_path,
               "is too close to the point before it to measure against the path's length up "
               "to it (" +
                   readable_text(before) + " m)");
    }
  }
  return points;
}

std::shared_ptr<const SampleTable> read_samples(const std::filesystem::path& file,
                                                const YAML::Node& node, const std::string& path,
                                                const SampleFileLayout& layout) {
  const std::filesystem::path samples = file.parent_path() / as_string(file, node, path);
  std::error_code ec;
  if (!std::filesystem::exists(samples, ec)) {
    throw_at(file, node, path, "no such file: " + samples.string());
  }
  if (!std::filesystem::is_regular_file(samples, ec)) {
    throw_at(file, node, path, "not a regular file: " + samples.string());
  }
  return read_sample_file(samples, layout);
}

}  // namespace

void read_parameters(YamlMap& map, const std::vector<ParameterSchema>& schema,
                     PathParameters& values) {
  for (const ParameterSchema& p : schema) {
    switch (p.kind) {
      case ParameterKind::kPoints:
        values.set_points(p.name, read_points(map.file(), map.required(p.name), map.path_of(p.name),
                                              p.min_count));
        continue;
      case ParameterKind::kSampleFile:
        values.set_samples(
            p.name, read_samples(map.file(), map.required(p.name), map.path_of(p.name), p.samples));
        continue;
      case ParameterKind::kNumber:
        break;
    }
    if (!p.default_value) {
      values.set(p.name, read_bounded_number(map.file(), map.required(p.name), map.path_of(p.name),
                                             p.bound));
    } else if (const std::optional<YAML::Node> node = map.optional(p.name)) {
      values.set(p.name, read_bounded_number(map.file(), *node, map.path_of(p.name), p.bound));
    } else {
      values.set(p.name, *p.default_value);
    }
  }
}

KeyDoc parameter_doc(const ParameterSchema& parameter) {
  switch (parameter.kind) {
    case ParameterKind::kPoints:
      return KeyDoc{parameter.name,
                    "list of [x, y]",
                    parameter.unit,
                    "required",
                    "at least " + std::to_string(parameter.min_count) +
                        " points, none equal to the one before it",
                    parameter.doc};
    case ParameterKind::kSampleFile: {
      const SampleFileLayout& layout = parameter.samples;
      return KeyDoc{
          parameter.name,
          "file",
          "",
          "required",
          "a CSV file relative to the scenario file: header " + accepted_headers(layout) +
              ", at least " + std::to_string(layout.min_rows) + " rows, " +
              (layout.columns.empty() ? std::string("its first column") : layout.columns.front()) +
              " strictly increasing",
          parameter.doc};
    }
    case ParameterKind::kNumber:
      break;
  }
  return KeyDoc{parameter.name,
                "number",
                parameter.unit,
                parameter.default_value ? readable_text(*parameter.default_value) : "required",
                bound_text(parameter.bound),
                parameter.doc};
}

}  // namespace wmr
