#include "sim/scenario/sweep_results.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/io/atomic_file.h"
#include "sim/io/input_error.h"
#include "sim/io/number_text.h"
#include "sim/io/text_file.h"

namespace wmr {
namespace {

constexpr const char* kManifestName = "sweep.manifest";
constexpr const char* kManifestFormat = "wmrsim-sweep";
constexpr int kManifestVersion = 2;

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string row_file_name(std::uint64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06llu.csv", static_cast<unsigned long long>(index));
  return name;
}

// sweep.manifest is a JSON object: {"format": "wmrsim-sweep", "version": 2, "name",
// "fingerprint" (16 hex digits), "runs", "header" (newline-terminated)}.
std::string manifest_text(const SweepManifest& m) {
  char fingerprint[17];
  std::snprintf(fingerprint, sizeof fingerprint, "%016llx",
                static_cast<unsigned long long>(m.fingerprint));
  nlohmann::ordered_json doc;
  doc["format"] = kManifestFormat;
  doc["version"] = kManifestVersion;
  doc["name"] = m.name;
  doc["fingerprint"] = fingerprint;
  doc["runs"] = m.runs;
  doc["header"] = m.header;
  // Replace rather than throw on a byte that is not UTF-8 (inputs are checked at load).
  return doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

// The manifest in `text`, or nothing when it is not JSON, has another format tag or
// version, or lacks a key, has one more, or has one of the wrong type.
std::optional<SweepManifest> parse_manifest(const std::string& text) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  const auto is_string = [&](const char* key) { return doc.contains(key) && doc[key].is_string(); };
  if (!doc.is_object() || doc.size() != 6 || !is_string("format") ||
      doc["format"] != kManifestFormat || !doc.contains("version") ||
      !doc["version"].is_number_integer() || doc["version"] != kManifestVersion ||
      !is_string("name") || !is_string("fingerprint") || !doc.contains("runs") ||
      !doc["runs"].is_number_unsigned() || !is_string("header")) {
    return std::nullopt;
  }
  SweepManifest m;
  m.name = doc["name"].get<std::string>();
  m.runs = doc["runs"].get<std::uint64_t>();
  m.header = doc["header"].get<std::string>();
  const std::string fingerprint = doc["fingerprint"].get<std::string>();
  const char* end = fingerprint.data() + fingerprint.size();
  const auto parsed = std::from_chars(fingerprint.data(), end, m.fingerprint, 16);
  if (fingerprint.size() != 16 || parsed.ec != std::errc() || parsed.ptr != end ||
      m.header.empty() || m.header.back() != '\n') {
    return std::nullopt;
  }
  return m;
}

}  // namespace

std::string results_header(const Sweep& sweep) {
  std::string header = "index,seed";
  // Appended piecewise: "," + string trips GCC 12's false -Wrestrict warning.
  for (const std::string& p : sweep.parameters) header.append(",").append(csv_field(p));
  for (const std::string& m : metric_names()) header.append(",").append(m);
  return header + ",status\n";
}

std::string results_row(const SweepRun& run, const std::optional<Metrics>& metrics,
                        const std::string& status) {
  std::string row = std::to_string(run.index) + "," + std::to_string(run.seed);
  for (const std::string& v : run.values) row.append(",").append(csv_field(v));
  if (metrics) {
    for (const auto& [name, value] : metric_values(*metrics)) {
      row.append(",").append(shortest_text(value));
    }
  } else {
    row += std::string(metric_names().size(), ',');
  }
  return row + "," + status + "\n";
}

SweepManifest manifest_of(const Sweep& sweep) {
  return {sweep.name, sweep.fingerprint, sweep.runs.size(), results_header(sweep)};
}

std::optional<SweepManifest> read_manifest(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kManifestName;
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::optional<SweepManifest> m = parse_manifest(read_text_file(path));
  if (!m) throw InputError(path.string() + ": not a wmrsim sweep manifest");
  return m;
}

void prepare_sweep_folder(const std::filesystem::path& dir, const SweepManifest& manifest) {
  std::error_code ec;
  std::filesystem::create_directories(dir / "runs", ec);
  if (ec || !std::filesystem::is_directory(dir / "runs")) {
    throw OutputError((dir / "runs").string() + ": cannot create the output folder" +
                      (ec ? " (" + ec.message() + ")" : std::string()));
  }
  if (const std::optional<SweepManifest> existing = read_manifest(dir)) {
    if (*existing == manifest) return;
    throw InputError(dir.string() + ": holds the results of another sweep (" + existing->name +
                     ", " + std::to_string(existing->runs) +
                     " runs, or the sweep or its base scenario changed); choose another --out");
  }
  // Shards sharing a folder may race here: each writes its own temporary and the
  // renames replace one identical manifest with another.
  const std::filesystem::path temp =
      dir / (std::string(".") + kManifestName + "." + std::to_string(::getpid()) + ".tmp");
  {
    std::ofstream out(temp, std::ios::binary);
    out << manifest_text(manifest);
    out.close();
    if (!out) {
      std::filesystem::remove(temp, ec);
      throw OutputError(temp.string() + ": cannot write the sweep manifest");
    }
  }
  std::filesystem::rename(temp, dir / kManifestName, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw OutputError((dir / kManifestName).string() + ": cannot write the sweep manifest");
  }
}

void write_run_row(const std::filesystem::path& dir, std::uint64_t index, const std::string& row) {
  write_file_atomically(dir / "runs" / row_file_name(index), row);
}

std::map<std::uint64_t, std::string> read_run_rows(const std::filesystem::path& dir) {
  std::map<std::uint64_t, std::string> rows;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "runs", ec)) {
    const std::string name = entry.path().filename().string();
    std::uint64_t index = 0;
    const auto parsed = std::from_chars(name.data(), name.data() + name.size(), index);
    if (parsed.ec != std::errc() || name != row_file_name(index) || !entry.is_regular_file()) {
      continue;
    }
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string row = text.str();
    if (row.empty() || row.back() != '\n' || row.find('\n') != row.size() - 1 ||
        row.rfind(std::to_string(index) + ",", 0) != 0) {
      continue;
    }
    rows.emplace(index, row);
  }
  return rows;
}

std::string row_status(const std::string& row) {
  const std::size_t comma = row.rfind(',');
  std::string status = comma == std::string::npos ? row : row.substr(comma + 1);
  if (!status.empty() && status.back() == '\n') status.pop_back();
  return status;
}

void write_results_table(const std::filesystem::path& path, const std::string& header,
                         const std::map<std::uint64_t, std::string>& rows) {
  AtomicFile file(path);
  file.stream() << header;
  for (const auto& [index, row] : rows) file.stream() << row;
  file.commit();
}

}  // namespace wmr
