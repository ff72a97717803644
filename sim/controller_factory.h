#pragma once

#include <memory>

#include "controller/tracking_controller.h"
#include "sim/scenario.h"

namespace wmr {

/// The tracking law a validated scenario asks for.
std::unique_ptr<TrackingController> make_controller(const ControllerConfig& config);

}  // namespace wmr
