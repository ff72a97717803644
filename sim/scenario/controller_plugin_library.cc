#include "sim/scenario/controller_plugin_library.h"

#include <dlfcn.h>

#include <string_view>
#include <utility>

#include "wmrsim/controller_plugin.h"

namespace wmr {
namespace {

std::string last_dl_error() {
  const char* error = dlerror();
  return error != nullptr ? error : "unknown error";
}

/// Runs a call into the plugin, turning what is not a std::exception into one so that
/// the run loop and the command guards report it rather than terminate.
template <class Call>
auto into_plugin(const char* what, Call&& call) {
  try {
    return std::forward<Call>(call)();
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw std::runtime_error(std::string(what) + " threw something that is not a std::exception");
  }
}

/// A plugin's law behind the TrackingController interface: the plugin deletes it, and
/// the library stays loaded until then.
class PluginController final : public TrackingController {
 public:
  PluginController(std::shared_ptr<const ControllerPluginLibrary> library,
                   const ControllerPluginEntry* entry, TrackingController* law)
      : library_(std::move(library)), entry_(entry), law_(law) {}
  ~PluginController() override { entry_->destroy(law_); }
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  ControllerOutput update(const ReferenceSample& reference, const Pose2& pose) override {
    return into_plugin("the plugin's update()", [&] { return law_->update(reference, pose); });
  }
  void reset() override {
    into_plugin("the plugin's reset()", [&] { law_->reset(); });
  }
  std::string_view name() const override { return law_->name(); }

 private:
  std::shared_ptr<const ControllerPluginLibrary> library_;  // outlives law_
  const ControllerPluginEntry* entry_;
  TrackingController* law_;
};

}  // namespace

std::shared_ptr<const ControllerPluginLibrary> ControllerPluginLibrary::open(
    const std::filesystem::path& file) {
  // A path with a '/' is never searched for in LD_LIBRARY_PATH or the system folders.
  const std::filesystem::path absolute = std::filesystem::absolute(file);
  dlerror();
  void* handle = dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw PluginLoadError("cannot load it: " + last_dl_error());
  dlerror();
  void* symbol = dlsym(handle, WMRSIM_CONTROLLER_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    dlclose(handle);
    throw PluginLoadError(
        "not a wmrsim controller plugin: it has no symbol " WMRSIM_CONTROLLER_PLUGIN_ENTRY_SYMBOL
        " (add WMRSIM_CONTROLLER_PLUGIN(YourLaw) to its source)");
  }
  using EntryFunction = const ControllerPluginEntry* (*)();
  const ControllerPluginEntry* entry = reinterpret_cast<EntryFunction>(symbol)();
  if (entry == nullptr) {
    dlclose(handle);
    throw PluginLoadError(WMRSIM_CONTROLLER_PLUGIN_ENTRY_SYMBOL "() returned no entry");
  }
  if (entry->abi_version != WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION) {
    const std::uint32_t version = entry->abi_version;
    dlclose(handle);
    throw PluginLoadError("built for controller plugin ABI version " + std::to_string(version) +
                          ", this wmrsim loads version " +
                          std::to_string(WMRSIM_CONTROLLER_PLUGIN_ABI_VERSION) +
                          ": rebuild it against this wmrsim's <wmrsim/controller_plugin.h>");
  }
  return std::shared_ptr<const ControllerPluginLibrary>(
      new ControllerPluginLibrary(file, handle, entry));
}

ControllerPluginLibrary::ControllerPluginLibrary(std::filesystem::path file, void* handle,
                                                 const ControllerPluginEntry* entry)
    : file_(std::move(file)), handle_(handle), entry_(entry) {}

ControllerPluginLibrary::~ControllerPluginLibrary() { dlclose(handle_); }

std::string ControllerPluginLibrary::class_name() const {
  return entry_->class_name != nullptr ? entry_->class_name : "";
}

std::unique_ptr<TrackingController> ControllerPluginLibrary::make(
    const ParameterValues& parameters) const {
  TrackingController* law =
      into_plugin("the plugin's constructor", [&] { return entry_->create(parameters); });
  if (law == nullptr) throw std::runtime_error("the plugin's constructor returned no law");
  return std::make_unique<PluginController>(shared_from_this(), entry_, law);
}

}  // namespace wmr
