#include "sim/scenario/scenario_schema_keys.h"

#include "sim/scenario/yaml_reader.h"

namespace wmr::scenario_schema_detail {

KeyDoc section_key(std::string name, std::string section, std::string doc, std::string type,
                   std::string default_text) {
  return KeyDoc{
      std::move(name),   std::move(type), "", std::move(default_text), "", std::move(doc), "", 0,
      std::move(section)};
}

KeyDoc string_key(std::string name, std::string doc) {
  return KeyDoc{std::move(name), "string", "", "", "", std::move(doc)};
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

void read_positive_numbers(const YAML::Node& node, const std::string& path,
                           const std::filesystem::path& file, std::size_t count, double* out) {
  const std::vector<double> v = as_number_list(file, node, path, count);
  for (std::size_t i = 0; i < count; ++i) {
    if (!(v[i] > 0.0)) {
      throw_at(file, node[i], path + "[" + std::to_string(i) + "]", "must be > 0");
    }
    out[i] = v[i];
  }
}

}  // namespace wmr::scenario_schema_detail
