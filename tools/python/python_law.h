#pragma once

// Python laws, shared by the wmrsim Python module (laws handed to wmrsim.run, and
// scenarios with `type: python` loaded inside a running interpreter) and the bridge
// module wmrsim-python.so (the same scenarios in `wmrsim`, which embeds one).
#include <pybind11/pybind11.h>

#include <string>

#include "controller/tracking_controller.h"
#include "sim/scenario/python_law_bridge.h"

namespace wmr {

/// A law written in Python: obj.update(reference, pose) -> (v, w), and obj.reset() when
/// it has one. Every call takes the GIL, so it may run on any thread; what the object
/// raises becomes a std::runtime_error with its type, message and place on one line.
class PythonController final : public TrackingController {
 public:
  PythonController(pybind11::object law, std::string name);
  ~PythonController() override;
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;

  ControllerOutput update(const ReferenceSample& reference, const Pose2& pose) override;
  void reset() override;
  std::string_view name() const override { return name_; }

 private:
  pybind11::object law_;
  std::string name_;
};

/// The raised exception `e` on one line: "TYPE: MESSAGE (FILE:LINE)", the place being
/// the innermost frame of its traceback.
std::string one_line(const pybind11::error_already_set& e);

/// Defines on `m` the types a law's update() receives: Pose (x, y, theta) and Reference
/// (x, y, theta, u_r, w_r, u_r_dot). `module_local`: visible to this library only, so
/// that the bridge's types never clash with the Python module's, imported beside them.
void define_law_argument_types(pybind11::module_& m, bool module_local);

/// The PythonLawBridge over this process's interpreter: the one running (inside
/// python3), else one started on first use, without Python's signal handlers, its GIL
/// released between calls.
const PythonLawBridge& interpreter_python_law_bridge();

}  // namespace wmr
