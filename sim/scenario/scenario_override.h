#pragma once

#include <string>

namespace wmr {

/// One value to put at a key path before loading: `key` dotted as a sweep writes it
/// ("physics.ground_friction", "initial_pose.1"), `value` a YAML value ("0.3", "[0, 1, 0]",
/// "{v: 1.0}"). From a sweep's `set:` and grid, the Python module's overrides and the
/// command line's --set.
struct ScenarioOverride {
  std::string key;
  std::string value;
};

}  // namespace wmr
