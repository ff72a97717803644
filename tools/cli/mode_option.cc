#include "tools/cli/mode_option.h"

namespace wmr {

void add_mode_option(CLI::App& command, std::optional<PlantMode>& mode, const std::string& help) {
  command
      .add_option_function<std::string>(
          "--mode",
          [&mode](const std::string& name) {
            mode = name == "kinematic" ? PlantMode::kKinematic : PlantMode::kPhysics;
          },
          help)
      ->check(CLI::IsMember({"kinematic", "physics"}));
}

}  // namespace wmr
