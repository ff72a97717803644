// A law built as if against a <wmrsim/controller_plugin.h> of plugin ABI version 999:
// wmrsim must refuse it before calling anything but its entry.
#include <wmrsim/controller_plugin.h>

#undef WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION
#define WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION 999

namespace {

class FutureLaw final : public wmr::TrackingController {
 public:
  explicit FutureLaw(const wmr::PluginParameters&) {}
  wmr::ControllerOutput update(const wmr::ReferenceSample&, const wmr::Pose2&) override {
    return {};
  }
  void reset() override {}
  std::string_view name() const override { return "future"; }
};

}  // namespace

WMRSIM_CONTROLLER_PLUGIN(FutureLaw)
