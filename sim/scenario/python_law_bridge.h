#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "controller/parameter_values.h"
#include "sim/scenario/external_law_factory.h"

namespace wmr {

/// The `controller` key a Python law's load problem belongs to.
enum class PythonLawKey { kModule, kClass, kParameters };

/// A Python class loaded as a scenario's law (`type: python`), or why it is not.
struct PythonLawLoad {
  std::shared_ptr<const ExternalLawFactory> factory;  // set unless `problem` is
  std::string law_name;                               // the name outputs give the law
  struct Problem {
    PythonLawKey key;
    std::string message;  // one line, without the file's place
  };
  std::optional<Problem> problem;
};

/// What loads Python laws for the scenario loader, which links no libpython: the bridge
/// module wmrsim-python.so that `wmrsim` loads (embedding the interpreter) and the wmrsim
/// Python module (inside a running interpreter) implement it alike
/// (tools/python/python_law.h). Header-only, so the bridge links no wmrsim library.
/// Thread-safe: every call takes the GIL.
class PythonLawBridge {
 public:
  virtual ~PythonLawBridge() = default;
  /// Imports `module_file` (once per file and process), finds `class_name` in it, builds
  /// one object from `parameters` (keyword arguments, in the order written) and checks
  /// that it has update(). The factory builds a new object per run; its laws' update()
  /// throws std::runtime_error with the exception Python raised, on one line.
  virtual PythonLawLoad load(const std::filesystem::path& module_file,
                             const std::string& class_name,
                             const ParameterValues& parameters) const = 0;
};

/// Changes whenever a type that crosses the bridge module's boundary changes size; the
/// module refuses a caller whose value differs (both are built from the same sources).
inline constexpr unsigned long kPythonLawBridgeAbi = (1ul << 48) + (sizeof(PythonLawLoad) << 24) +
                                                     (sizeof(ParameterValues) << 8) +
                                                     sizeof(std::filesystem::path);

/// The bridge module's entry point (symbol kPythonLawBridgeSymbol): the bridge, or
/// nullptr for a caller built with another kPythonLawBridgeAbi.
using PythonLawBridgeEntry = const PythonLawBridge* (*)(unsigned long abi);
inline constexpr char kPythonLawBridgeSymbol[] = "wmrsim_python_law_bridge";

/// Why no Python bridge is available (its module is missing, Python is not installed):
/// the loader places the message at `controller.type`.
class PythonBridgeUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Returns the bridge, loading it on first use; throws PythonBridgeUnavailable.
using PythonLawBridgeSource = const PythonLawBridge& (*)();

/// Sets where this program's scenarios get their Python laws from (the `wmrsim` command
/// line: its bridge module; the Python module: itself). Unset, `type: python` is bad
/// input. Call before loading scenarios; not thread-safe against loads.
void set_python_law_bridge_source(PythonLawBridgeSource source);

/// The bridge, or PythonBridgeUnavailable when none was set or it cannot be loaded.
const PythonLawBridge& python_law_bridge();

}  // namespace wmr
