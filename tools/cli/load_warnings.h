#pragma once

#include "sim/scenario/scenario.h"

namespace wmr {

/// Reports each of the scenario's load_warnings through warn() (sim/io/warning.h), where
/// every other warning goes: "wmrsim: warning: ..." on stderr.
void print_load_warnings(const Scenario& scenario);

}  // namespace wmr
