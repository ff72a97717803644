#pragma once

#include <filesystem>

#include "sim/scenario/python_law_bridge.h"

namespace wmr {

/// Where `wmrsim` looks for its Python bridge: `wmrsim-python.so` in the folder of the
/// running executable, in the build tree and where `cmake --install` puts both (bin/).
std::filesystem::path python_bridge_module_path();

/// The bridge of the module, loaded (dlopen) on the first call and never closed (the
/// interpreter it embeds lives until exit). Throws PythonBridgeUnavailable naming the
/// module when it is missing, cannot be loaded (no libpython) or belongs to another
/// build. The source `wmrsim` gives set_python_law_bridge_source.
const PythonLawBridge& python_bridge_module();

}  // namespace wmr
