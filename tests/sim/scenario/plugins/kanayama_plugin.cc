// Kanayama's law (controller/kanayama_controller.h) as a plugin, from the SDK alone:
// the same operations in the same order as the built-in and its tracking_error(), so
// that a run gives the built-in's numbers exactly. Gains kx, ky and ktheta are required;
// a negative one is refused.
#include <wmrsim/controller_plugin.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace {

double required_gain(const wmr::PluginParameters& p, const char* name) {
  const double value = p.number(name);
  if (value < 0.0) throw std::invalid_argument(std::string(name) + " must be >= 0");
  return value;
}

/// controller/angle.h's wrap to (-pi, pi].
double wrap_angle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, kTwoPi);
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

class KanayamaPlugin final : public wmr::TrackingController {
 public:
  explicit KanayamaPlugin(const wmr::PluginParameters& p)
      : kx_(required_gain(p, "kx")),
        ky_(required_gain(p, "ky")),
        ktheta_(required_gain(p, "ktheta")) {}

  wmr::ControllerOutput update(const wmr::ReferenceSample& r, const wmr::Pose2& q) override {
    // tracking_error() with look-ahead 0, term for term.
    const double dx = (r.pose.x - q.x) + 0.0 * (std::cos(r.pose.theta) - std::cos(q.theta));
    const double dy = (r.pose.y - q.y) + 0.0 * (std::sin(r.pose.theta) - std::sin(q.theta));
    const double c = std::cos(q.theta);
    const double s = std::sin(q.theta);
    const double x_e = c * dx + s * dy;
    const double y_e = -s * dx + c * dy;
    const double phi_e = wrap_angle(r.pose.theta - q.theta);
    wmr::ControllerOutput out;
    out.command.v = r.u_r * std::cos(phi_e) + kx_ * x_e;
    out.command.w = r.w_r + r.u_r * (ky_ * y_e + ktheta_ * std::sin(phi_e));
    return out;
  }
  void reset() override {}
  std::string_view name() const override { return "kanayama_plugin"; }

 private:
  double kx_;      // [1/s]
  double ky_;      // [1/m^2]
  double ktheta_;  // [1/m]
};

}  // namespace

WMRSIM_CONTROLLER_PLUGIN(KanayamaPlugin)
