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
  // The gains `wmrsim compare` runs this law with when it is not the scenario's own.
  ParameterValues comparison_gains;
  // Builds the law from gains validated against `gains` and the control period h [s].
  std::function<std::unique_ptr<TrackingController>(const ParameterValues& gains, double period)>
      make;
};

using ControllerRegistry = NameRegistry<ControllerEntry>;

/// The entry's comparison gains with every declared default filled in.
ParameterValues comparison_gains(const ControllerEntry& entry);

/// The registry every scenario is loaded against, holding the built-in laws
/// (sim/scenario/builtin_controllers.cc) from its first use.
ControllerRegistry& controller_registry();

}  // namespace wmr
