// The bridge module wmrsim-python.so: `wmrsim` loads it (tools/cli/python_bridge_module.h)
// only when a scenario names a Python law, so that no other run maps libpython. Its
// entry point is its only export.
#include "sim/scenario/python_law_bridge.h"
#include "tools/python/python_law.h"

extern "C" __attribute__((visibility("default"))) const wmr::PythonLawBridge*
wmrsim_python_law_bridge(unsigned long abi) {
  if (abi != wmr::kPythonLawBridgeAbi) return nullptr;
  return &wmr::interpreter_python_law_bridge();
}
