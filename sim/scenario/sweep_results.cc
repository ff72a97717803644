#include "sim/scenario/sweep_results.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <vector>

#include "sim/io/atomic_file.h"
#include "sim/io/fnv1a.h"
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

// True when `row` is one whole CSV record (RFC 4180): newline-terminated, its quotes
// balanced, and no line break outside quotes but the last (a swept string may hold one).
bool is_one_record(const std::string& row) {
  if (row.empty() || row.back() != '\n') return false;
  bool quoted = false;
  for (std::size_t i = 0; i + 1 < row.size(); ++i) {
    if (row[i] == '"') {
      quoted = !quoted;
    } else if ((row[i] == '\n' || row[i] == '\r') && !quoted) {
      return false;
    }
  }
  return !quoted;
}

// Fields of a CSV record (RFC 4180 quoting), its final newline excluded.
std::size_t csv_field_count(const std::string& record) {
  std::size_t fields = 1;
  bool quoted = false;
  for (const char c : record) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++fields;
  }
  return fields;
}

// The line after a run's row in runs/<index>.csv: a hash of the row keyed by the sweep's
// fingerprint, so that an edited, cut or transplanted row is not taken for a result.
constexpr const char* kSealPrefix = "# wmrsim-row ";

std::string row_seal(const std::string& row, const SweepManifest& manifest) {
  const std::uint64_t hash = fnv1a(kFnv1aOffset ^ manifest.fingerprint, row);
  char text[40];
  std::snprintf(text, sizeof text, "%s%016llx\n", kSealPrefix,
                static_cast<unsigned long long>(hash));
  return text;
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

// The status field of a row (its last field), as written.
std::string row_status_field(const std::string& row) {
  const std::size_t comma = row.rfind(',');
  std::string status = comma == std::string::npos ? row : row.substr(comma + 1);
  if (!status.empty() && status.back() == '\n') status.pop_back();
  return status;
}

// The statuses a sweep's row may hold: a run that ended (ok, missed, diverged, lost its
// path), one that threw, one whose worker crashed. An interrupted run writes no row.
bool can_end_a_sweep_run(RunStatus status) {
  return status == RunStatus::kOk || status == RunStatus::kThresholdMissed ||
         status == RunStatus::kDiverged || status == RunStatus::kLostPath ||
         status == RunStatus::kError || status == RunStatus::kCrashed;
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
                        RunStatus status) {
  std::string row = std::to_string(run.index) + "," + std::to_string(run.seed);
  for (const std::string& v : run.values) row.append(",").append(csv_field(v));
  if (metrics) {
    for (const auto& [name, value] : metric_values(*metrics)) {
      row.append(",").append(shortest_text(value));
    }
  } else {
    row += std::string(metric_names().size(), ',');
  }
  return row + "," + to_string(status) + "\n";
}

std::uint64_t program_identity() {
  static const std::uint64_t identity = [] {
    std::uint64_t hash = kFnv1aOffset;
    std::ifstream in("/proc/self/exe", std::ios::binary);
    std::vector<char> chunk(1 << 20);
    while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
      hash = fnv1a(hash, std::string_view(chunk.data(), static_cast<std::size_t>(in.gcount())));
    }
    return hash;
  }();
  return identity;
}

SweepManifest manifest_of(const Sweep& sweep) {
  // Another build may compute other numbers: its rows must not join this one's.
  const std::uint64_t fingerprint = (sweep.fingerprint ^ program_identity()) * 0x100000001b3ULL;
  return {sweep.name, fingerprint, sweep.runs.size(), results_header(sweep)};
}

std::optional<SweepManifest> read_manifest(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kManifestName;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::optional<SweepManifest> m = parse_manifest(read_text_file(path));
  if (!m) throw InputError(path.string() + ": not a wmrsim sweep manifest");
  return m;
}

void prepare_sweep_folder(const std::filesystem::path& dir, const SweepManifest& manifest) {
  std::error_code ec;
  std::filesystem::create_directories(dir / "runs", ec);
  if (ec || !std::filesystem::is_directory(dir / "runs", ec)) {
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

void write_run_row(const std::filesystem::path& dir, std::uint64_t index, const std::string& row,
                   const SweepManifest& manifest) {
  write_file_atomically(dir / "runs" / row_file_name(index), row + row_seal(row, manifest));
}

bool has_run_row(const std::filesystem::path& dir, std::uint64_t index) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / "runs" / row_file_name(index), ec);
}

RunRows read_run_rows(const std::filesystem::path& dir, const SweepManifest& manifest) {
  RunRows found;
  std::error_code ec;
  const std::size_t fields = csv_field_count(manifest.header);
  for (const auto& entry : std::filesystem::directory_iterator(dir / "runs", ec)) {
    const std::string name = entry.path().filename().string();
    std::uint64_t index = 0;
    const auto parsed = std::from_chars(name.data(), name.data() + name.size(), index);
    if (parsed.ec != std::errc() || name != row_file_name(index)) continue;
    const auto reject = [&](const std::string& why) {
      found.rejected.push_back(entry.path().string() + ": " + why);
    };
    std::string text;
    try {
      text = read_text_file(entry.path());
    } catch (const InputError&) {
      reject("unreadable");
      continue;
    }
    // The row, then its seal on a line of its own.
    const std::size_t seal_at = text.rfind(kSealPrefix);
    if (seal_at == std::string::npos || seal_at == 0) {
      reject("not a whole row");
      continue;
    }
    const std::string row = text.substr(0, seal_at);
    if (text.substr(seal_at) != row_seal(row, manifest)) {
      reject("its seal does not match its row (edited, or of another sweep)");
      continue;
    }
    if (!is_one_record(row) || row.rfind(std::to_string(index) + ",", 0) != 0 ||
        csv_field_count(row) != fields || index >= manifest.runs) {
      reject("not a row of this sweep");
      continue;
    }
    const std::string status = row_status_field(row);
    const std::optional<RunStatus> known = parse_run_status(status);
    if (!known || !can_end_a_sweep_run(*known)) {
      reject("unknown status '" + status + "'");
      continue;
    }
    found.rows.emplace(index, row);
  }
  return found;
}

RunStatus row_status(const std::string& row) {
  return parse_run_status(row_status_field(row)).value_or(RunStatus::kError);
}

void write_results_table(const std::filesystem::path& path, const std::string& header,
                         const std::map<std::uint64_t, std::string>& rows) {
  AtomicFile file(path);
  file.stream() << header;
  for (const auto& [index, row] : rows) file.stream() << row;
  file.commit();
}

}  // namespace wmr
