#pragma once

#include <memory>

#include "controller/parameter_values.h"
#include "controller/tracking_controller.h"

namespace wmr {

/// What builds the law a scenario brings instead of naming a registered one: a controller
/// plugin library (sim/scenario/controller_plugin_library.h) or a Python class
/// (sim/scenario/python_law_bridge.h). Header-only: the Python bridge module implements it
/// without linking any wmrsim library.
class ExternalLawFactory {
 public:
  virtual ~ExternalLawFactory() = default;
  /// A new law built from the scenario's `controller.parameters`. Throws what the law's
  /// constructor throws, as a std::exception.
  virtual std::unique_ptr<TrackingController> make(const ParameterValues& parameters) const = 0;
};

}  // namespace wmr
