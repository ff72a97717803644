#pragma once

// A JUnit file as the command tests read it (`wmrsim check --junit`).

#include <tinyxml2.h>

#include <filesystem>

namespace wmr::testing {

/// The JUnit file at `path`: the totals of its <testsuites> and its first test case.
class JunitFile {
 public:
  explicit JunitFile(const std::filesystem::path& path)
      : loaded_(document_.LoadFile(path.c_str()) == tinyxml2::XML_SUCCESS) {}

  /// Whether the file was read and parsed.
  bool loaded() const { return loaded_; }
  /// An attribute of <testsuites> ("tests", "failures", "errors"); -1 when absent.
  int total(const char* attribute) const {
    const tinyxml2::XMLElement* suites = document_.FirstChildElement("testsuites");
    return suites ? suites->IntAttribute(attribute, -1) : -1;
  }
  /// The first <testcase> of the first <testsuite>; null when there is none.
  const tinyxml2::XMLElement* first_case() const {
    const tinyxml2::XMLElement* suites = document_.FirstChildElement("testsuites");
    const tinyxml2::XMLElement* suite = suites ? suites->FirstChildElement("testsuite") : nullptr;
    return suite ? suite->FirstChildElement("testcase") : nullptr;
  }

 private:
  tinyxml2::XMLDocument document_;  // before loaded_, which reads it
  bool loaded_;
};

}  // namespace wmr::testing
