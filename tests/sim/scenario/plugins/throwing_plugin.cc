// A law whose update() throws on call number `fail_at` (1-based, default 3): a
// std::runtime_error, or with `non_standard: 1` an int, which is no std::exception; with
// `exit_code: N` (N >= 0) it calls std::exit(N) instead, as a careless plugin might, and
// with `signal: N` (N > 0) it raises signal N (11: as a plugin that dereferences null).
// Until then it commands the reference's own velocities.
#include <wmrsim/controller_plugin.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>

namespace {

class ThrowingPlugin final : public wmr::TrackingController {
 public:
  explicit ThrowingPlugin(const wmr::PluginParameters& p)
      : fail_at_(static_cast<long>(p.number("fail_at", 3.0))),
        non_standard_(p.number("non_standard", 0.0) != 0.0),
        exit_code_(static_cast<int>(p.number("exit_code", -1.0))),
        signal_(static_cast<int>(p.number("signal", 0.0))) {}

  wmr::ControllerOutput update(const wmr::ReferenceSample& r, const wmr::Pose2&) override {
    if (++calls_ == fail_at_) {
      if (exit_code_ >= 0) std::exit(exit_code_);
      if (signal_ > 0) std::raise(signal_);
      if (non_standard_) throw 42;
      throw std::runtime_error("no solution for this pose");
    }
    wmr::ControllerOutput out;
    out.command = {r.u_r, r.w_r};
    return out;
  }
  void reset() override { calls_ = 0; }
  std::string_view name() const override { return "thrower"; }

 private:
  long fail_at_;
  bool non_standard_;
  int exit_code_;
  int signal_;
  long calls_{0};
};

}  // namespace

WMRSIM_CONTROLLER_PLUGIN(ThrowingPlugin)
