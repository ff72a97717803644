#pragma once

/// The wmrsim controller plugin SDK: a tracking law built as a shared library (a CMake
/// MODULE against `wmrsim::controller_plugin`) that a scenario loads with
/// `controller: {type: plugin, library: PATH, period: H, parameters: {...}}`.
///
///   #include <wmrsim/controller_plugin.h>
///
///   class MyLaw final : public wmr::TrackingController {
///    public:
///     explicit MyLaw(const wmr::PluginParameters& p) : kx_(p.number("kx")) {}
///     wmr::ControllerOutput update(const wmr::ReferenceSample& r,
///                                  const wmr::Pose2& q) override;
///     void reset() override {}
///     std::string_view name() const override { return "my_law"; }
///    private:
///     double kx_;
///   };
///   WMRSIM_CONTROLLER_PLUGIN(MyLaw)
///
/// Contract:
/// - The constructor receives the scenario's `controller.parameters` (finite numbers,
///   any names). It throws when they do not suit the law: `p.number("kx")` throws
///   std::out_of_range for a parameter the scenario lacks. wmrsim builds one instance
///   while loading the scenario, so such a throw is bad input (exit code 2) placed at
///   the scenario's `controller.parameters`, before anything runs.
/// - update() is called once per control period (`controller.period`) with the
///   reference and the pose the robot believes it has (odometry or ground truth); it
///   returns the unsaturated command (the scenario's limits apply afterwards). A throw
///   ends the run with a controller error naming the law, the step and the time (exit
///   code 4); in a sweep that run's row has status `error`.
/// - One instance per run, never shared between threads; reset() forgets any state.
/// - name() names the law in outputs (summary.json, `wmrsim compare`); the string
///   must live as long as the instance.
///
/// This header needs the standard library only, and a plugin links no wmrsim library.
/// It must be built with the same C++ standard library as wmrsim (on Debian, g++ with
/// libstdc++'s default ABI): PluginParameters holds std::string and std::vector.
/// The types below form the plugin ABI; wmrsim refuses a plugin built against another
/// WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION.

#include <cstdint>
#include <type_traits>

#include "controller/parameter_values.h"
#include "controller/tracking_controller.h"

/// Bumped whenever a type below, or the layout of PluginEntry, changes.
#define WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION 1

namespace wmr {

/// The numbers of a scenario's `controller.parameters`.
using PluginParameters = ParameterValues;

/// What the symbol `wmrsim_controller_plugin` (made by WMRSIM_CONTROLLER_PLUGIN)
/// returns. `abi_version` comes first and stays first in every version, so that wmrsim
/// can read it before trusting the rest.
struct ControllerPluginEntry {
  std::uint32_t abi_version;  // WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION the plugin was built with
  const char* class_name;     // the C++ class, for messages
  // A new law from the scenario's parameters (throws what its constructor throws).
  TrackingController* (*create)(const PluginParameters& parameters);
  // Deletes a law that `create` returned, inside the plugin.
  void (*destroy)(TrackingController* law) noexcept;
};

}  // namespace wmr

/// The name of the entry symbol, for dlsym.
#define WMRSIM_CONTROLLER_PLUGIN_ENTRY_SYMBOL "wmrsim_controller_plugin"

/// Makes `Class` (a wmr::TrackingController constructible from const
/// wmr::PluginParameters&) the law of this plugin. Use it once, at namespace scope, in
/// one source file of the library, without a semicolon after it.
#define WMRSIM_CONTROLLER_PLUGIN(Class)                                                 \
  static_assert(std::is_base_of_v<::wmr::TrackingController, Class>,                    \
                #Class " must derive from wmr::TrackingController");                    \
  static_assert(std::is_constructible_v<Class, const ::wmr::PluginParameters&>,         \
                #Class " needs a constructor taking const wmr::PluginParameters&");     \
  extern "C" __attribute__((visibility("default"))) const ::wmr::ControllerPluginEntry* \
  wmrsim_controller_plugin() {                                                          \
    static const ::wmr::ControllerPluginEntry entry{                                    \
        WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION, #Class,                                   \
        [](const ::wmr::PluginParameters& parameters) -> ::wmr::TrackingController* {   \
          return new Class(parameters);                                                 \
        },                                                                              \
        [](::wmr::TrackingController* law) noexcept { delete law; }};                   \
    return &entry;                                                                      \
  }
