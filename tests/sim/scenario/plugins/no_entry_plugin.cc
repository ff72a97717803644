// A law built into a shared library without WMRSIM_CONTROLLER_PLUGIN: it has no entry
// symbol, so wmrsim must refuse it.
#include <wmrsim/controller_plugin.h>

namespace {

class ForgottenLaw final : public wmr::TrackingController {
 public:
  wmr::ControllerOutput update(const wmr::ReferenceSample&, const wmr::Pose2&) override {
    return {};
  }
  void reset() override {}
  std::string_view name() const override { return "forgotten"; }
};

}  // namespace

// Something to keep the library from being empty.
extern "C" __attribute__((visibility("default"))) int wmrsim_not_an_entry() {
  ForgottenLaw law;
  return static_cast<int>(law.name().size());
}
