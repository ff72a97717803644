#include "sim/scenario/schema_reader.h"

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

void read_parameters(YamlMap& map, const std::vector<ParameterSchema>& schema,
                     ParameterValues& values) {
  for (const ParameterSchema& p : schema) {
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
  return KeyDoc{parameter.name,
                "number",
                parameter.unit,
                parameter.default_value ? readable_text(*parameter.default_value) : "required",
                bound_text(parameter.bound),
                parameter.doc};
}

}  // namespace wmr
