// The wmrsim Python module (pybind11): load scenarios, run them with their own law (a
// `type: python` one too) or a Python object, read metrics and log columns as numpy
// arrays, or drive the loop step by step. The package wrapper is
// tools/python/wmrsim/__init__.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/execution/run_execution.h"
#include "sim/execution/run_verdict.h"
#include "sim/io/input_error.h"
#include "sim/outputs/log_recorder.h"
#include "sim/scenario/python_law_bridge.h"
#include "sim/scenario/scenario_loader.h"
#include "tools/cli/run_report.h"
#include "tools/python/python_law.h"

namespace py = pybind11;

namespace wmr {
namespace {

/// What a run gives back to Python.
struct PythonResult {
  RunOutcome outcome;
  std::shared_ptr<const LogRecorder> log;

  std::string status() const { return to_string(outcome.result.status); }
  py::dict metrics() const {
    py::dict d;
    for (const auto& [name, value] : metric_values(outcome.metrics))
      d[py::str(std::string(name))] = value;
    return d;
  }
  py::list checks() const {
    py::list list;
    for (const ExpectationResult& c : outcome.checks) {
      py::dict d;
      d["metric"] = c.metric;
      d["min"] = c.min ? py::cast(*c.min) : py::none();
      d["max"] = c.max ? py::cast(*c.max) : py::none();
      d["value"] = c.value;
      d["passed"] = c.passed;
      list.append(d);
    }
    return list;
  }
  py::dict columns() const {
    py::dict d;
    const auto& table = log_columns();
    for (std::size_t c = 0; c < kLogColumns; ++c) {
      const std::vector<double> values = log->column(c);
      d[py::str(table[c].name)] =
          py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
    }
    return d;
  }
};

/// Lets Python's signal handlers run while a run steps (the GIL is held throughout): a
/// Ctrl-C stops the run as the command-line tool's does, and run() then raises Python's
/// KeyboardInterrupt. It arrived only after the whole run.
class PythonSignalCheck final : public RunObserver {
 public:
  void on_step(const StepRecord&) override {
    // Every 256 steps: a check costs about a microsecond, a step more than that.
    if (++steps_ % 256 != 0 || stop_.load()) return;
    if (PyErr_CheckSignals() != 0) stop_ = true;  // the exception stays set for the caller
  }
  const std::atomic<bool>* flag() const { return &stop_; }

 private:
  std::uint64_t steps_{0};
  std::atomic<bool> stop_{false};
};

PythonResult run_scenario(const Scenario& scenario, const py::object& controller,
                          const std::optional<std::filesystem::path>& out) {
  auto log = std::make_shared<LogRecorder>(scenario.log.rate);
  PythonSignalCheck signals;
  RunObserver* observers[] = {log.get(), &signals};
  std::unique_ptr<TrackingController> law;
  if (!controller.is_none()) {
    law = std::make_unique<PythonController>(
        controller,
        "python " + py::str(py::type::of(controller).attr("__name__")).cast<std::string>());
  }
  PythonResult result;
  result.outcome = execute_run(scenario, out.value_or(std::filesystem::path()), observers,
                               signals.flag(), std::move(law));
  if (signals.flag()->load()) throw py::error_already_set();  // KeyboardInterrupt, say
  // The folder `wmrsim run` writes (without plots, frames or video): report.md last.
  if (out) write_run_report(scenario, result.outcome, *out);
  result.log = log;
  return result;
}

/// The loop driven from Python: advance() runs physics steps up to the next control
/// tick, where the caller reads `reference` and `pose` and answers with command(v, w).
class Stepper {
 public:
  Stepper(const Stepper&) = delete;  // verdict_ refers to this object's scenario_
  Stepper& operator=(const Stepper&) = delete;
  explicit Stepper(const Scenario& scenario)
      : scenario_(scenario),
        simulation_(make_simulation(scenario_)),
        verdict_(std::make_unique<RunVerdict>(scenario_)),
        log_(std::make_shared<LogRecorder>(scenario_.log.rate)) {
    std::vector<RunObserver*> observers(verdict_->observers().begin(), verdict_->observers().end());
    observers.push_back(log_.get());
    simulation_->start(observers);
  }

  /// True at a control tick awaiting command(); false once the run has ended.
  bool advance() {
    if (observation_) throw std::logic_error("answer the control tick with command(v, w) first");
    while (!simulation_->control_due()) {
      if (!simulation_->advance()) return false;
    }
    observation_ = simulation_->observe();
    return true;
  }
  void command(double v, double w) {
    if (!observation_)
      throw std::logic_error("command(v, w) answers a control tick: call advance() first");
    observation_.reset();
    ControllerOutput out;
    out.command = {v, w};
    simulation_->command(out);
  }
  const Simulation::Observation& observation() const {
    if (!observation_) throw std::logic_error("no control tick: call advance() first");
    return *observation_;
  }
  py::dict state() const {
    const PlantState& s = simulation_->state();
    py::dict d;
    d["x"] = s.pose.x;
    d["y"] = s.pose.y;
    d["theta"] = s.pose.theta;
    d["v"] = s.v;
    d["w"] = s.w;
    d["v_lat"] = s.v_lat;
    d["wheel_w_l"] = s.wheel_w_l;
    d["wheel_w_r"] = s.wheel_w_r;
    d["slip_l"] = s.slip_l;
    d["slip_r"] = s.slip_r;
    return d;
  }
  /// Ends the run (the remaining steps are taken with the last command) and returns
  /// its result, metrics and log.
  PythonResult result() {
    if (!result_) {
      if (observation_) command(0.0, 0.0);
      while (simulation_->advance()) {
      }
      PythonResult r;
      // As execute_run judges a run: a Python-driven loop never ends ok where `wmrsim run`
      // would not (an overflowed metric, a robot that lost its path).
      r.outcome = verdict_->conclude(simulation_->finish(), *simulation_);
      r.log = log_;
      result_ = r;
    }
    return *result_;
  }

 private:
  Scenario scenario_;
  std::unique_ptr<Simulation> simulation_;
  std::unique_ptr<RunVerdict> verdict_;  // refers to scenario_
  std::shared_ptr<LogRecorder> log_;
  std::optional<Simulation::Observation> observation_;
  std::optional<PythonResult> result_;
};

}  // namespace
}  // namespace wmr

PYBIND11_MODULE(_wmrsim, m) {
  using namespace wmr;
  m.doc() = "wmrsim: trajectory-tracking testbed for differential-drive robots";
  // Every problem of a file, one per line, as the command line prints them.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const InputError& e) {
      std::string text;
      for (const std::string& message : e.messages()) text += (text.empty() ? "" : "\n") + message;
      input_error(text.c_str());
    }
  });
  py::register_exception<ControllerError>(m, "ControllerError", PyExc_RuntimeError);

  define_law_argument_types(m, /*module_local=*/false);
  // A scenario naming a Python law (`type: python`) gets it from this interpreter.
  set_python_law_bridge_source(
      []() -> const PythonLawBridge& { return interpreter_python_law_bridge(); });

  py::class_<Scenario>(m, "Scenario", "A loaded, validated scenario")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("source", [](const Scenario& s) { return s.source; })
      .def_property_readonly("mode",
                             [](const Scenario& s) { return std::string(to_string(s.mode)); })
      .def_property_readonly("controller", [](const Scenario& s) { return s.controller.type; })
      .def_property_readonly("trajectory", [](const Scenario& s) { return s.trajectory.type; })
      .def_property_readonly("duration", [](const Scenario& s) { return s.duration; })
      .def_property_readonly("dt", [](const Scenario& s) { return s.physics.dt; })
      .def_property_readonly("control_period",
                             [](const Scenario& s) { return s.controller.period; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.seed; })
      .def("__repr__", [](const Scenario& s) {
        return "<wmrsim.Scenario " + s.name + ": " + to_string(s.mode) + ", " + s.controller.type +
               ">";
      });

  py::class_<PythonResult>(m, "Result", "What a run produced")
      .def_property_readonly("status", &PythonResult::status)
      .def_property_readonly("reason",
                             [](const PythonResult& r) { return r.outcome.result.reason; })
      .def_property_readonly("steps", [](const PythonResult& r) { return r.outcome.result.steps; })
      .def_property_readonly("simulated_time",
                             [](const PythonResult& r) { return r.outcome.result.simulated_time; })
      .def_property_readonly("wall_time", [](const PythonResult& r) { return r.outcome.wall_time; })
      .def_property_readonly("metrics", &PythonResult::metrics)
      .def_property_readonly("checks", &PythonResult::checks)
      .def_property_readonly("log", &PythonResult::columns);

  m.def(
      "_load_scenario",
      [](const std::filesystem::path& path,
         const std::vector<std::pair<std::string, std::string>>& overrides,
         const std::optional<std::string>& mode) {
        ScenarioLoadOptions options;
        if (mode) {
          if (*mode != "kinematic" && *mode != "physics") {
            throw InputError("mode: expected kinematic or physics (got " + *mode + ")");
          }
          options.mode_override =
              *mode == "kinematic" ? PlantMode::kKinematic : PlantMode::kPhysics;
        }
        std::vector<ScenarioOverride> list;
        for (const auto& [key, value] : overrides) list.push_back({key, value});
        return load_scenario(path, list, options);
      },
      py::arg("path"), py::arg("overrides"), py::arg("mode"));
  m.def("_run", &run_scenario, py::arg("scenario"), py::arg("controller"), py::arg("out"));

  py::class_<Stepper>(m, "Simulation",
                      "The loop driven step by step: advance() to a control tick, read reference "
                      "and pose, answer with command(v, w); result() at the end")
      .def(py::init<const Scenario&>(), py::arg("scenario"))
      .def("advance", &Stepper::advance)
      .def("command", &Stepper::command, py::arg("v"), py::arg("w"))
      .def_property_readonly("t", [](const Stepper& s) { return s.observation().t; })
      .def_property_readonly("reference",
                             [](const Stepper& s) { return s.observation().reference; })
      .def_property_readonly("pose", [](const Stepper& s) { return s.observation().feedback; })
      .def_property_readonly("state", &Stepper::state)
      .def("result", &Stepper::result);
}
