// Input-output feedback linearisation of the unicycle about a point ahead of the axle
// (as in De Luca, Oriolo and Vendittelli, "Control of wheeled mobile robots: an
// experimental overview", 2001), as a wmrsim controller plugin.
//
// The point P = (x + b cos theta, y + b sin theta), b > 0 ahead of the axle centre,
// moves with
//   P' = [cos theta, -b sin theta; sin theta, b cos theta] [v; w],
// a matrix invertible for every b != 0. The reference's point P_r, b ahead of the
// reference pose, moves with P_r' = u_r (cos theta_r, sin theta_r) + b w_r (-sin theta_r,
// cos theta_r). Asking P' = P_r' + k (P_r - P) and solving for (v, w):
//   v = cos theta u_x + sin theta u_y,   w = (-sin theta u_x + cos theta u_y) / b,
// so the point error obeys e' = -k e and decays as exp(-k t). The heading is left to
// the internal dynamics, which converge for forward references (u_r > 0): the axle
// centre then follows the reference too.
//
// Parameters: gain k [1/s], > 0, required; offset b [m], > 0, default 0.3.
#include <wmrsim/controller_plugin.h>

#include <cmath>
#include <stdexcept>

namespace {

class FeedbackLinearization final : public wmr::TrackingController {
 public:
  explicit FeedbackLinearization(const wmr::PluginParameters& p)
      : gain_(p.number("gain")), offset_(p.number("offset", 0.3)) {
    if (!(gain_ > 0.0)) throw std::invalid_argument("gain must be > 0");
    if (!(offset_ > 0.0)) throw std::invalid_argument("offset must be > 0");
  }

  wmr::ControllerOutput update(const wmr::ReferenceSample& r, const wmr::Pose2& q) override {
    const double c = std::cos(q.theta), s = std::sin(q.theta);
    const double c_r = std::cos(r.pose.theta), s_r = std::sin(r.pose.theta);
    // The point P and its reference, b ahead.
    const double px = q.x + offset_ * c, py = q.y + offset_ * s;
    const double px_r = r.pose.x + offset_ * c_r, py_r = r.pose.y + offset_ * s_r;
    // P_r' + k (P_r - P).
    const double ux = r.u_r * c_r - offset_ * r.w_r * s_r + gain_ * (px_r - px);
    const double uy = r.u_r * s_r + offset_ * r.w_r * c_r + gain_ * (py_r - py);
    wmr::ControllerOutput out;
    out.command.v = c * ux + s * uy;
    out.command.w = (-s * ux + c * uy) / offset_;
    return out;
  }
  void reset() override {}  // no state
  std::string_view name() const override { return "feedback_linearization"; }

 private:
  double gain_;    // k [1/s]
  double offset_;  // b [m]
};

}  // namespace

WMRSIM_CONTROLLER_PLUGIN(FeedbackLinearization)
