#include "tools/python/python_law.h"

#include <pybind11/embed.h>

#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace wmr {

std::string one_line(const py::error_already_set& e) {
  std::string text = py::str(e.type().attr("__name__")).cast<std::string>();
  const std::string message = py::str(e.value()).cast<std::string>();
  if (!message.empty()) text += ": " + message;
  // The innermost frame of the law's own code: importlib's frames (a syntax error's
  // only ones) are "<frozen ...>", and an exception raised before any frame (a call
  // with a wrong keyword) has no traceback.
  std::string place;
  for (py::object tb = py::reinterpret_borrow<py::object>(e.trace()); tb && !tb.is_none();
       tb = tb.attr("tb_next")) {
    const std::string file =
        py::str(tb.attr("tb_frame").attr("f_code").attr("co_filename")).cast<std::string>();
    if (file.empty() || file.front() == '<') continue;
    place = " (" + file.substr(file.find_last_of('/') + 1) + ":" +
            py::str(tb.attr("tb_lineno")).cast<std::string>() + ")";
  }
  text += place;
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

PythonController::PythonController(py::object law, std::string name)
    : law_(std::move(law)), name_(std::move(name)) {}

PythonController::~PythonController() {
  py::gil_scoped_acquire gil;
  law_ = py::object();
  // An embedded interpreter is never finalized: what the law printed is flushed here.
  for (const char* stream : {"stdout", "stderr"}) {
    try {
      py::module_::import("sys").attr(stream).attr("flush")();
    } catch (const py::error_already_set&) {
    }
  }
}

ControllerOutput PythonController::update(const ReferenceSample& reference, const Pose2& pose) {
  py::gil_scoped_acquire gil;
  py::object answer;
  try {
    answer = law_.attr("update")(reference, pose);
  } catch (const py::error_already_set& e) {
    throw std::runtime_error(one_line(e));
  }
  ControllerOutput out;
  try {
    const auto [v, w] = answer.cast<std::pair<double, double>>();
    out.command = {v, w};
  } catch (const py::cast_error&) {
    throw std::runtime_error("update() must return (v, w) as two numbers, got " +
                             py::repr(answer).cast<std::string>());
  }
  return out;
}

void PythonController::reset() {
  py::gil_scoped_acquire gil;
  try {
    if (py::hasattr(law_, "reset")) law_.attr("reset")();
  } catch (const py::error_already_set& e) {
    throw std::runtime_error(one_line(e));
  }
}

void define_law_argument_types(py::module_& m, bool module_local) {
  py::class_<Pose2>(m, "Pose", "A planar pose: x, y [m], theta [rad]",
                    py::module_local(module_local))
      .def(py::init<double, double, double>(), py::arg("x") = 0.0, py::arg("y") = 0.0,
           py::arg("theta") = 0.0)
      .def_readonly("x", &Pose2::x)
      .def_readonly("y", &Pose2::y)
      .def_readonly("theta", &Pose2::theta)
      .def("__repr__", [](const Pose2& p) {
        return "Pose(x=" + std::to_string(p.x) + ", y=" + std::to_string(p.y) +
               ", theta=" + std::to_string(p.theta) + ")";
      });

  py::class_<ReferenceSample>(m, "Reference",
                              "The reference at a control tick: pose, speed u_r [m/s], turn "
                              "rate w_r [rad/s], acceleration u_r_dot [m/s^2]",
                              py::module_local(module_local))
      .def_property_readonly("x", [](const ReferenceSample& r) { return r.pose.x; })
      .def_property_readonly("y", [](const ReferenceSample& r) { return r.pose.y; })
      .def_property_readonly("theta", [](const ReferenceSample& r) { return r.pose.theta; })
      .def_readonly("u_r", &ReferenceSample::u_r)
      .def_readonly("w_r", &ReferenceSample::w_r)
      .def_readonly("u_r_dot", &ReferenceSample::u_r_dot);
}

namespace {

/// A class (or any callable) of a loaded module: each make() calls it with the
/// parameters as keyword arguments.
class PythonLawClass final : public ExternalLawFactory {
 public:
  PythonLawClass(py::object law_class, std::string name)
      : class_(std::move(law_class)), name_(std::move(name)) {}
  ~PythonLawClass() override {
    py::gil_scoped_acquire gil;
    class_ = py::object();
  }
  PythonLawClass(const PythonLawClass&) = delete;
  PythonLawClass& operator=(const PythonLawClass&) = delete;

  /// A new object, or the error_already_set its constructor raised.
  py::object construct(const ParameterValues& parameters) const {
    py::dict arguments;
    for (const auto& [name, value] : parameters.entries()) arguments[py::str(name)] = value;
    return class_(**arguments);
  }

  std::unique_ptr<TrackingController> make(const ParameterValues& parameters) const override {
    py::gil_scoped_acquire gil;
    try {
      return std::make_unique<PythonController>(construct(parameters), name_);
    } catch (const py::error_already_set& e) {
      throw std::runtime_error(one_line(e));
    }
  }

 private:
  py::object class_;
  std::string name_;
};

/// The classes a module defines, for the message naming a class it lacks.
std::string defined_classes(const py::module_& module) {
  std::string names;
  for (const auto& [key, value] : module.attr("__dict__").cast<py::dict>()) {
    if (!py::isinstance<py::type>(value) || !py::hasattr(value, "__module__") ||
        !value.attr("__module__").equal(module.attr("__name__"))) {
      continue;
    }
    if (!names.empty()) names += ", ";
    names += py::str(key).cast<std::string>();
  }
  return names.empty() ? "none" : names;
}

class InterpreterBridge final : public PythonLawBridge {
 public:
  PythonLawLoad load(const std::filesystem::path& module_file, const std::string& class_name,
                     const ParameterValues& parameters) const override {
    start_interpreter();
    py::gil_scoped_acquire gil;
    PythonLawLoad load;
    const auto refuse = [&](PythonLawKey key, std::string message) {
      load.problem = PythonLawLoad::Problem{key, std::move(message)};
      return load;
    };
    py::module_ module;
    try {
      module = import(module_file);
    } catch (const py::error_already_set& e) {
      return refuse(PythonLawKey::kModule, "raised on import: " + one_line(e));
    }
    if (!py::hasattr(module, class_name.c_str())) {
      return refuse(PythonLawKey::kClass, "no such class in " + module_file.filename().string() +
                                              " (it defines " + defined_classes(module) + ")");
    }
    py::object law_class = module.attr(class_name.c_str());
    if (!PyCallable_Check(law_class.ptr())) {
      return refuse(PythonLawKey::kClass,
                    "not a class: " + py::repr(law_class).cast<std::string>());
    }
    auto factory = std::make_shared<PythonLawClass>(law_class, class_name);
    py::object law;
    try {
      law = factory->construct(parameters);
    } catch (const py::error_already_set& e) {
      return refuse(PythonLawKey::kParameters, one_line(e));
    }
    if (!py::hasattr(law, "update") || !PyCallable_Check(law.attr("update").ptr())) {
      return refuse(PythonLawKey::kClass, "its objects have no method update(reference, pose)");
    }
    law = py::object();
    load.factory = std::move(factory);
    load.law_name = class_name;
    return load;
  }

 private:
  /// Inside python3 the interpreter runs and the wmrsim module defined the argument
  /// types; in `wmrsim` the first load starts one. It is never finalized: objects of it
  /// may live until exit, and finalizing under a forked worker is not safe.
  static void start_interpreter() {
    static std::once_flag started;
    std::call_once(started, [] {
      if (Py_IsInitialized()) return;
      py::initialize_interpreter(/*init_signal_handlers=*/false);
      auto types = py::reinterpret_steal<py::module_>(PyModule_New("_wmrsim_law_types"));
      define_law_argument_types(types, /*module_local=*/true);
      types.release();      // never freed: the types must outlive every law, to exit
      PyEval_SaveThread();  // each call takes the GIL (py::gil_scoped_acquire)
    });
  }

  /// `file` executed as a module (whatever its suffix), once per file and process: later
  /// loads share it. Named after the file's stem unless that names a module already
  /// imported. The GIL guards the cache (two threads importing one file at once may both
  /// execute it; the first is kept).
  py::module_ import(const std::filesystem::path& file) const {
    const std::string key = std::filesystem::absolute(file).lexically_normal().string();
    if (const auto found = modules_->find(key); found != modules_->end()) return found->second;
    const py::module_ util = py::module_::import("importlib.util");
    const py::dict loaded = py::module_::import("sys").attr("modules");
    std::string name = file.stem().string();
    for (int n = 2; loaded.contains(name); ++n)
      name = file.stem().string() + "_" + std::to_string(n);
    const py::object loader =
        py::module_::import("importlib.machinery").attr("SourceFileLoader")(name, key);
    const py::object spec = util.attr("spec_from_loader")(name, loader);
    py::module_ module = util.attr("module_from_spec")(spec);
    loaded[py::str(name)] = module;  // what dataclasses and pickle look up
    try {
      spec.attr("loader").attr("exec_module")(module);
    } catch (const py::error_already_set&) {
      PyDict_DelItemString(loaded.ptr(), name.c_str());
      throw;
    }
    modules_->emplace(key, module);
    return module;
  }

  // Never freed, like the interpreter: a destructor at exit would run without the GIL.
  std::map<std::string, py::module_>* modules_ = new std::map<std::string, py::module_>;
};

}  // namespace

const PythonLawBridge& interpreter_python_law_bridge() {
  static const InterpreterBridge* bridge = new InterpreterBridge;
  return *bridge;
}

}  // namespace wmr
