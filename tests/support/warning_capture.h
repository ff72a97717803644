#pragma once

// Collects the warnings given (sim/io/warning.h) while it lives, for tests that assert
// what a load or a run warned about.
#include <string>
#include <vector>

#include "sim/io/warning.h"

namespace wmr::testing {

class WarningCapture {
 public:
  WarningCapture()
      : previous_(set_warning_handler([this](const std::string& text) { lines.push_back(text); })) {
  }
  ~WarningCapture() { set_warning_handler(previous_); }
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;
  std::vector<std::string> lines;

 private:
  WarningHandler previous_;
};

}  // namespace wmr::testing
