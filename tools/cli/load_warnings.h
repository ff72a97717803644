#pragma once

#include <cstdio>

#include "sim/scenario/scenario.h"

namespace wmr {

/// Writes each of the scenario's load_warnings as "wmrsim: warning: ..." to `out`.
void print_load_warnings(const Scenario& scenario, std::FILE* out = stderr);

}  // namespace wmr
