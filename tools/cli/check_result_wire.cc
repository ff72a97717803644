#include "tools/cli/check_result_wire.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace wmr {
namespace {

class Writer {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void number(double v) { raw(&v, sizeof v); }
  void flag(bool v) { u64(v ? 1 : 0); }
  void text(const std::string& s) {
    u64(s.size());
    bytes_ += s;
  }
  void maybe(const std::optional<double>& v) {
    flag(v.has_value());
    if (v) number(*v);
  }
  void pairs(const std::vector<std::pair<std::string, std::string>>& list) {
    u64(list.size());
    for (const auto& [a, b] : list) {
      text(a);
      text(b);
    }
  }
  std::string take() { return std::move(bytes_); }

 private:
  void raw(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  std::uint64_t u64() {
    std::uint64_t v = 0;
    raw(&v, sizeof v);
    return v;
  }
  double number() {
    double v = 0.0;
    raw(&v, sizeof v);
    return v;
  }
  bool flag() { return u64() != 0; }
  std::string text() {
    const std::uint64_t size = count(1);
    std::string s = bytes_.substr(at_, size);
    at_ += size;
    return s;
  }
  std::optional<double> maybe() {
    if (!flag()) return std::nullopt;
    return number();
  }
  std::vector<std::pair<std::string, std::string>> pairs() {
    std::vector<std::pair<std::string, std::string>> list(count(16));
    for (auto& [a, b] : list) {
      a = text();
      b = text();
    }
    return list;
  }
  /// A count of items of at least `item_bytes` each, checked against what is left.
  std::uint64_t count(std::uint64_t item_bytes) {
    const std::uint64_t n = u64();
    if (n > (bytes_.size() - at_) / item_bytes) throw std::runtime_error("a count past the end");
    return n;
  }
  void expect_end() const {
    if (at_ != bytes_.size()) throw std::runtime_error("bytes past the end of a check result");
  }

 private:
  void raw(void* data, std::size_t size) {
    if (bytes_.size() - at_ < size) throw std::runtime_error("a truncated check result");
    std::memcpy(data, bytes_.data() + at_, size);
    at_ += size;
  }
  const std::string& bytes_;
  std::size_t at_{0};
};

void write_scenario(Writer& w, const CheckedScenario& s) {
  w.text(s.name);
  w.text(s.folder);
  w.text(s.file);
  w.u64(static_cast<std::uint64_t>(s.status));
  w.u64(s.metrics.size());
  for (const auto& [name, value] : s.metrics) {
    w.text(name);
    w.number(value);
  }
}

CheckedScenario read_scenario(Reader& r) {
  CheckedScenario s;
  s.name = r.text();
  s.folder = r.text();
  s.file = r.text();
  s.status = static_cast<RunStatus>(r.u64());
  s.metrics.resize(r.count(16));
  for (auto& [name, value] : s.metrics) {
    name = r.text();
    value = r.number();
  }
  return s;
}

}  // namespace

std::string encode_check_result(const CheckedScenarioResult& result) {
  Writer w;
  w.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(result.exit_code)));
  const JunitTestCase& c = result.test_case;
  w.text(c.name);
  w.text(c.classname);
  w.text(c.file);
  w.number(c.time);
  w.u64(static_cast<std::uint64_t>(c.outcome));
  w.text(c.type);
  w.text(c.message);
  w.text(c.details);
  w.pairs(c.properties);
  w.text(c.system_out);
  const ScenarioReport& s = result.report;
  write_scenario(w, s.run);
  w.flag(s.ran);
  w.text(s.message);
  w.u64(s.checks.size());
  for (const ExpectationResult& e : s.checks) {
    w.text(e.metric);
    w.maybe(e.max);
    w.maybe(e.min);
    w.number(e.value);
    w.flag(e.passed);
  }
  w.pairs(s.facts);
  return w.take();
}

CheckedScenarioResult decode_check_result(const std::string& bytes) {
  Reader r(bytes);
  CheckedScenarioResult result;
  result.exit_code = static_cast<int>(static_cast<std::int64_t>(r.u64()));
  JunitTestCase& c = result.test_case;
  c.name = r.text();
  c.classname = r.text();
  c.file = r.text();
  c.time = r.number();
  c.outcome = static_cast<JunitTestCase::Outcome>(r.u64());
  c.type = r.text();
  c.message = r.text();
  c.details = r.text();
  c.properties = r.pairs();
  c.system_out = r.text();
  ScenarioReport& s = result.report;
  s.run = read_scenario(r);
  s.ran = r.flag();
  s.message = r.text();
  s.checks.resize(r.count(40));
  for (ExpectationResult& e : s.checks) {
    e.metric = r.text();
    e.max = r.maybe();
    e.min = r.maybe();
    e.value = r.number();
    e.passed = r.flag();
  }
  s.facts = r.pairs();
  r.expect_end();
  return result;
}

}  // namespace wmr
