#include "tools/report/check_record.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/io/message_text.h"
#include "sim/io/text_file.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A regular file of bounded size (read_text_file): a FIFO or a device in a baseline
// folder would block the check or never end.
json parse_json_file(const fs::path& path) {
  const std::string text = read_text_file(path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte is the offset of the error; a line number reads better.
    const std::string& s = text;
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, s.size());
    const long line = 1 + std::count(s.begin(), s.begin() + static_cast<long>(at), '\n');
    throw InputError(path.string() + ":" + std::to_string(line) + ": not valid JSON (" + e.what() +
                     ")");
  }
}

std::string string_field(const json& object, const char* key, const fs::path& file,
                         const std::string& where) {
  const auto found = object.find(key);
  if (found == object.end() || !found->is_string()) {
    throw InputError(file.string() + ": " + where + key + ": expected a string (got " +
                     (found == object.end() ? std::string("nothing") : found->dump()) + ")");
  }
  return found->get<std::string>();
}

RunStatus status_field(const json& object, const fs::path& file, const std::string& where) {
  const std::string name = string_field(object, "status", file, where);
  const std::optional<RunStatus> status = parse_run_status(name);
  if (!status) {
    throw InputError(file.string() + ": " + where + "status: not a status wmrsim writes (got \"" +
                     name + "\")");
  }
  return *status;
}

// Metrics and status of ROOT/FOLDER/summary.json into `scenario`.
void read_summary(const fs::path& root, CheckedScenario& scenario) {
  const fs::path path = root / scenario.folder / "summary.json";
  const json summary = parse_json_file(path);
  if (!summary.is_object()) throw InputError(path.string() + ": expected a JSON object");
  scenario.status = status_field(summary, path, "");
  if (scenario.name.empty()) scenario.name = string_field(summary, "scenario", path, "");
  if (scenario.file.empty()) scenario.file = summary.value("scenario_file", std::string());
  const auto metrics = summary.find("metrics");
  if (metrics == summary.end() || !metrics->is_object()) {
    throw InputError(path.string() + ": metrics: expected an object of numbers");
  }
  for (const auto& [name, value] : metrics->items()) {
    if (value.is_number()) {
      scenario.metrics.emplace_back(name, value.get<double>());
    } else if (value.is_null()) {
      // nlohmann writes NaN and inf as null: a run whose metric was not finite.
      scenario.metrics.emplace_back(name, std::numeric_limits<double>::quiet_NaN());
    } else {
      throw InputError(path.string() + ": metrics." + name + ": expected a number (got " +
                       value.dump() + ")");
    }
  }
  scenario.trajectory = read_log_trajectory(root / scenario.folder / "log.csv");
}

}  // namespace

void write_check_record(const fs::path& root, const std::vector<CheckedScenario>& scenarios) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CheckedScenario& s : scenarios) {
    list.push_back({{"name", s.name},
                    {"folder", s.folder},
                    {"file", s.file},
                    {"status", to_string(s.status)}});
  }
  nlohmann::ordered_json doc;
  doc["scenarios"] = list;
  fs::create_directories(root);
  write_file_atomically(
      root / "check.json",
      doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
}

std::vector<CheckedScenario> read_check_baseline(const fs::path& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    throw InputError(root.string() + ": --baseline needs an earlier check's output folder (got " +
                     "no such folder)");
  }
  std::vector<CheckedScenario> scenarios;
  const fs::path record = root / "check.json";
  if (fs::exists(record, ec)) {
    const json doc = parse_json_file(record);
    const auto list = doc.is_object() ? doc.find("scenarios") : doc.end();
    if (list == doc.end() || !list->is_array()) {
      throw InputError(record.string() + ": scenarios: expected an array");
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
      const json& entry = (*list)[i];
      const std::string where = "scenarios[" + std::to_string(i) + "].";
      if (!entry.is_object()) throw InputError(record.string() + ": " + where + " not an object");
      CheckedScenario s;
      s.name = string_field(entry, "name", record, where);
      s.folder = string_field(entry, "folder", record, where);
      s.file = string_field(entry, "file", record, where);
      s.status = status_field(entry, record, where);
      if (s.folder.empty() || fs::path(s.folder).is_absolute() ||
          s.folder.find("..") != std::string::npos) {
        throw InputError(record.string() + ": " + where + "folder: expected a folder name (got \"" +
                         quoted_text(s.folder) + "\")");
      }
      // Names reach the terminal and the reports: as a scenario's own name, no control
      // characters (an ESC from a baseline's check.json drove the terminal).
      for (const auto& [key, text] : {std::pair{"name", &s.name}, {"folder", &s.folder}}) {
        if (escaped_controls(*text) != *text) {
          throw InputError(record.string() + ": " + where + key +
                           ": must not hold control characters (got \"" + quoted_text(*text) +
                           "\")");
        }
      }
      if (fs::exists(root / s.folder / "summary.json", ec)) read_summary(root, s);
      scenarios.push_back(std::move(s));
    }
    return scenarios;
  }
  std::vector<fs::path> folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(root, ec)) {
    if (entry.is_directory(ec) && fs::is_regular_file(entry.path() / "summary.json", ec)) {
      folders.push_back(entry.path().filename());
    }
  }
  std::sort(folders.begin(), folders.end());
  if (folders.empty()) {
    throw InputError(root.string() + ": --baseline: no check.json and no */summary.json in this " +
                     "folder (got an empty or foreign folder)");
  }
  for (const fs::path& folder : folders) {
    CheckedScenario s;
    s.folder = folder.string();
    read_summary(root, s);
    scenarios.push_back(std::move(s));
  }
  return scenarios;
}

}  // namespace wmr
