#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "controller/parameter_values.h"
#include "controller/tracking_controller.h"
#include "sim/scenario/external_law_factory.h"

namespace wmr {

struct ControllerPluginEntry;

/// Why a controller plugin cannot be used: the library does not load, lacks the entry
/// symbol or was built for another plugin ABI. The message says what is wrong without
/// the file's place; the scenario loader places it at `controller.library`.
class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A controller plugin (controller/plugin/wmrsim/controller_plugin.h) loaded with
/// dlopen(RTLD_NOW | RTLD_LOCAL): every symbol is resolved at load, none leaks into
/// other plugins. The library stays loaded while this object or any law it made lives
/// (each law holds a shared_ptr to it); dlclose runs when the last of them is gone.
/// Loading the same file twice shares the loader's reference-counted handle. make()
/// keeps no state of its own; whether laws may be built concurrently is up to the
/// plugin's constructor.
class ControllerPluginLibrary final : public ExternalLawFactory,
                                      public std::enable_shared_from_this<ControllerPluginLibrary> {
 public:
  /// Loads `file` (a path; never looked up in the library search path). Throws
  /// PluginLoadError when it does not load, has no `wmrsim_controller_plugin` symbol or
  /// its ABI version is not WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION.
  static std::shared_ptr<const ControllerPluginLibrary> open(const std::filesystem::path& file);

  ~ControllerPluginLibrary() override;
  ControllerPluginLibrary(const ControllerPluginLibrary&) = delete;
  ControllerPluginLibrary& operator=(const ControllerPluginLibrary&) = delete;

  /// A new law built by the plugin's constructor from `parameters`, keeping this
  /// library loaded. Throws what the constructor throws (anything that is not a
  /// std::exception becomes a std::runtime_error). The law's update() throws what the
  /// plugin's throws, with the same conversion.
  std::unique_ptr<TrackingController> make(const ParameterValues& parameters) const override;

  const std::filesystem::path& file() const { return file_; }
  /// The C++ class the plugin registered.
  std::string class_name() const;

 private:
  ControllerPluginLibrary(std::filesystem::path file, void* handle,
                          const ControllerPluginEntry* entry);

  std::filesystem::path file_;
  void* handle_;                        // from dlopen, closed in the destructor
  const ControllerPluginEntry* entry_;  // inside the library
};

}  // namespace wmr
