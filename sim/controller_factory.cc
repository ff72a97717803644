#include "sim/controller_factory.h"

namespace wmr {

std::unique_ptr<TrackingController> make_controller(const ControllerConfig& config) {
  switch (config.type) {
    case ControllerType::kImprovedSmc:
      return std::make_unique<ImprovedSlidingModeController>(config.improved_smc, config.period);
    case ControllerType::kClassicSmc:
      return std::make_unique<ClassicSlidingModeController>(config.classic_smc);
    case ControllerType::kKanayama:
      return std::make_unique<KanayamaController>(config.kanayama);
  }
  return nullptr;
}

}  // namespace wmr
