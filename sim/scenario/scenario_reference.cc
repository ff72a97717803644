#include "sim/scenario/scenario_reference.h"

#include "sim/scenario/schema.h"

namespace wmr {
namespace {

std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

/// "the reference path" -> "The reference path."
std::string sentence(std::string text) {
  if (!text.empty() && text.front() >= 'a' && text.front() <= 'z') {
    text.front() = static_cast<char>(text.front() - 'a' + 'A');
  }
  return text + ".";
}

}  // namespace

std::string scenario_reference_markdown() {
  std::string md =
      "# Scenario reference\n\n"
      "Generated from the declared schema (`sim/scenario/scenario_schema*.cc` and the\n"
      "registered controllers and trajectories) by `wmrsim reference`; do not edit by hand.\n"
      "Scenario files are strict: an unknown, duplicate or missing required key, a wrong\n"
      "type or a value out of its bounds is an error naming the file, line, column, key\n"
      "path and value (exit code 2). Units are SI; angles are radians.\n";
  for (const SectionDoc& section : scenario_schema()) {
    const std::string path = section.path.empty() ? "Top level" : code(section.path);
    md += "\n## " + path;
    if (!section.variant.empty()) {
      md += " for type ";
      for (std::size_t begin = 0, end = 0; end != std::string::npos; begin = end + 1) {
        end = section.variant.find('|', begin);
        md += (begin == 0 ? "" : " or ") + code(section.variant.substr(begin, end - begin));
      }
    }
    md += "\n\n" + sentence(section.doc) + "\n\n";
    if (section.keys.empty()) {
      md += "No keys.\n";
      continue;
    }
    md += "| key | type | unit | default | valid | description |\n";
    md += "| --- | --- | --- | --- | --- | --- |\n";
    for (const KeyDoc& k : section.keys) {
      const std::string where = k.section.empty() ? "" : " (see " + code(k.section) + ")";
      md += "| " + code(k.name) + " | " + cell(k.type) + " | " + cell(k.unit) + " | " +
            cell(k.default_text) + " | " + cell(k.bounds) + " | " + cell(k.doc) + where + " |\n";
    }
  }
  return md;
}

}  // namespace wmr
