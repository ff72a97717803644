#pragma once

#include <stdexcept>
#include <string>

namespace wmr {

/// Bad input: a file, key or value the user must fix (exit code 2). The message is
/// complete, e.g. "scenario.yaml:4:7: physics.dt: must be > 0 (got -0.001)".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wmr
