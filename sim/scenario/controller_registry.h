#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller/parameter_values.h"
#include "controller/tracking_controller.h"
#include "sim/scenario/name_registry.h"
#include "sim/scenario/schema.h"

namespace wmr {

/// A tracking law a scenario can name in `controller.type`.
struct ControllerEntry {
  std::string name;                    // controller.type
  std::string doc;                     // one line, for the reference
  std::vector<ParameterSchema> gains;  // controller.gains, declared once here
  // The law's defaults for the gains without a declared default: what a scenario's
  // `gains:` leaves out, and what `wmrsim compare` runs the law with when it is not the
  // scenario's own.
  ParameterValues default_gains;
  // Builds the law from gains validated against `gains` and the control period h [s].
  std::function<std::unique_ptr<TrackingController>(const ParameterValues& gains, double period)>
      make;
};

using ControllerRegistry = NameRegistry<ControllerEntry>;

/// Every gain of the entry at its default: default_gains, and each declared default.
ParameterValues default_gains(const ControllerEntry& entry);

/// The entry's gains as a scenario reads them: each declared gain with its default
/// (declared, or from default_gains), so that every gain may be left out.
std::vector<ParameterSchema> gains_with_defaults(const ControllerEntry& entry);

/// The registry every scenario is loaded against, holding the built-in laws
/// (sim/scenario/builtin_controllers.cc) from its first use.
ControllerRegistry& controller_registry();

}  // namespace wmr
