#include "sim/scenario/python_law_bridge.h"

namespace wmr {
namespace {

PythonLawBridgeSource bridge_source = nullptr;

}  // namespace

void set_python_law_bridge_source(PythonLawBridgeSource source) { bridge_source = source; }

const PythonLawBridge& python_law_bridge() {
  if (bridge_source == nullptr) {
    throw PythonBridgeUnavailable(
        "this program loads no Python laws (the wmrsim command line and the wmrsim Python "
        "module do)");
  }
  return bridge_source();
}

}  // namespace wmr
