#pragma once

#include <string>

namespace wmr {

/// The scenario reference, scenarios/REFERENCE.md: every section and key of the
/// declared schema (sim/scenario/schema.h) as Markdown tables. `wmrsim reference`
/// prints it; a test fails when the committed copy differs.
std::string scenario_reference_markdown();

}  // namespace wmr
