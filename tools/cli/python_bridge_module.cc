#include "tools/cli/python_bridge_module.h"

#include <dlfcn.h>

#include <optional>
#include <string>

#include "tools/cli/executable_directory.h"

namespace wmr {
namespace {

constexpr char kPythonBridgeModuleName[] = "wmrsim-python.so";

[[noreturn]] void throw_unavailable(const std::string& why) {
  throw PythonBridgeUnavailable(
      "needs the Python bridge " + python_bridge_module_path().string() + ", which " + why +
      " (it is built and installed next to the wmrsim executable when python3-dev and "
      "pybind11-dev are installed)");
}

const PythonLawBridge& load_bridge() {
  const std::filesystem::path module = python_bridge_module_path();
  // RTLD_GLOBAL: Python's own extension modules (math, numpy) find libpython's symbols
  // in the global scope, as they do in python3. Never closed: the interpreter lives on.
  void* handle = dlopen(module.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* error = dlerror();
    throw_unavailable(std::string("cannot be loaded: ") +
                      (error != nullptr ? error : "dlopen failed"));
  }
  void* entry = dlsym(handle, kPythonLawBridgeSymbol);
  if (entry == nullptr) throw_unavailable(std::string("has no ") + kPythonLawBridgeSymbol);
  const PythonLawBridge* bridge =
      reinterpret_cast<PythonLawBridgeEntry>(entry)(kPythonLawBridgeAbi);
  if (bridge == nullptr) throw_unavailable("was built from other sources than this wmrsim");
  return *bridge;
}

}  // namespace

std::filesystem::path python_bridge_module_path() {
  const std::optional<std::filesystem::path> folder = executable_directory();
  if (!folder) return kPythonBridgeModuleName;  // no /proc: the name alone, for dlopen
  return *folder / kPythonBridgeModuleName;
}

const PythonLawBridge& python_bridge_module() {
  static const PythonLawBridge& bridge = load_bridge();  // a throw leaves it for a retry
  return bridge;
}

}  // namespace wmr
