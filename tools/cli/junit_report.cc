#include "tools/cli/junit_report.h"

#include <tinyxml2.h>

#include <cstdint>
#include <cstdio>
#include <optional>

#include "sim/io/utf8.h"

namespace wmr {
namespace {

// The printer escapes markup but passes every other byte through, so what XML 1.0
// forbids even escaped (control characters other than tab, newline, return) and
// bytes that are not UTF-8 are replaced here.
std::string xml_safe(const std::string& text) {
  std::string safe = text;
  for (char& c : safe) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 && c != '\t' && c != '\n' && c != '\r') c = '?';
  }
  std::size_t checked = 0;
  while (const std::optional<std::size_t> bad =
             first_invalid_utf8(std::string_view(safe).substr(checked))) {
    safe[checked + *bad] = '?';
    checked += *bad + 1;
  }
  return safe;
}

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  return text;
}

void push_text_attribute(tinyxml2::XMLPrinter& printer, const char* name,
                         const std::string& value) {
  printer.PushAttribute(name, xml_safe(value).c_str());
}

void push_counts(tinyxml2::XMLPrinter& printer, const JunitReport& report, int failures,
                 int errors) {
  printer.PushAttribute("tests", static_cast<std::uint64_t>(report.test_cases.size()));
  printer.PushAttribute("failures", failures);
  printer.PushAttribute("errors", errors);
}

}  // namespace

std::string junit_xml(const JunitReport& report) {
  int failures = 0;
  int errors = 0;
  double total_time = 0.0;
  for (const JunitTestCase& c : report.test_cases) {
    failures += c.outcome == JunitTestCase::Outcome::kFailure ? 1 : 0;
    errors += c.outcome == JunitTestCase::Outcome::kError ? 1 : 0;
    total_time += c.time;
  }
  tinyxml2::XMLPrinter printer;
  printer.PushDeclaration("xml version=\"1.0\" encoding=\"UTF-8\"");
  printer.OpenElement("testsuites");
  push_text_attribute(printer, "name", report.name);
  push_counts(printer, report, failures, errors);
  printer.PushAttribute("time", seconds(total_time).c_str());
  printer.OpenElement("testsuite");
  push_text_attribute(printer, "name", report.name);
  push_counts(printer, report, failures, errors);
  printer.PushAttribute("skipped", 0);
  printer.PushAttribute("time", seconds(total_time).c_str());
  for (const JunitTestCase& c : report.test_cases) {
    printer.OpenElement("testcase");
    push_text_attribute(printer, "name", c.name);
    push_text_attribute(printer, "classname", c.classname);
    push_text_attribute(printer, "file", c.file);
    printer.PushAttribute("time", seconds(c.time).c_str());
    if (!c.properties.empty()) {
      printer.OpenElement("properties");
      for (const auto& [name, value] : c.properties) {
        printer.OpenElement("property");
        push_text_attribute(printer, "name", name);
        push_text_attribute(printer, "value", value);
        printer.CloseElement();
      }
      printer.CloseElement();
    }
    if (c.outcome != JunitTestCase::Outcome::kPassed) {
      printer.OpenElement(c.outcome == JunitTestCase::Outcome::kFailure ? "failure" : "error");
      push_text_attribute(printer, "message", c.message);
      push_text_attribute(printer, "type", c.type);
      printer.PushText(xml_safe(c.details).c_str());
      printer.CloseElement();
    }
    if (!c.system_out.empty()) {
      printer.OpenElement("system-out");
      printer.PushText(xml_safe(c.system_out).c_str());
      printer.CloseElement();
    }
    printer.CloseElement();
  }
  printer.CloseElement();
  printer.CloseElement();
  return printer.CStr();
}

}  // namespace wmr
