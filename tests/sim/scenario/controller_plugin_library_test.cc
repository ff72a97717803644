// Tests controller plugins loaded with dlopen (sim/scenario/controller_plugin_library.h)
// and run through scenarios: a plugin computing Kanayama's law reproduces the built-in's
// metrics, the library outlives every law it made, broken libraries are refused with
// what is wrong, and what a plugin throws reaches the run loop as a std::exception.
#include "sim/scenario/controller_plugin_library.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/execution/run_execution.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = WMRSIM_SOURCE_DIR;
const fs::path kKanayamaPlugin = WMRSIM_TEST_PLUGIN_kanayama_plugin;
const fs::path kThrowingPlugin = WMRSIM_TEST_PLUGIN_throwing_plugin;
const fs::path kNoEntryPlugin = WMRSIM_TEST_PLUGIN_no_entry_plugin;
const fs::path kWrongAbiPlugin = WMRSIM_TEST_PLUGIN_wrong_abi_plugin;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A shipped scenario with its `controller:` block (up to the next top-level key)
/// replaced by `controller`, parsed as if it were that file, so that its paths resolve.
Scenario shipped_with_controller(const std::string& scenario, const std::string& controller) {
  const fs::path file = kSource / "scenarios" / scenario;
  std::string text = slurp(file);
  const std::size_t begin = text.find("\ncontroller:\n") + 1;
  std::size_t end = text.find("\n", begin);
  while (end + 1 < text.size() && text[end + 1] == ' ') end = text.find("\n", end + 1);
  text.replace(begin, end + 1 - begin, controller);
  return parse_scenario(text, file);
}

std::string kanayama_plugin_block(const std::string& parameters) {
  return "controller:\n  type: plugin\n  period: 0.1\n  library: " + kKanayamaPlugin.string() +
         "\n  parameters: " + parameters + "\n  limits: {v: 1.5, w: 1.5}\n";
}

/// Same law, same gains: the plugin must give the built-in's metrics. Both compute the
/// same floating-point operations in the same order, so the runs agree to the last bit;
/// 1e-9 leaves room only for a compiler reordering one of them.
void expect_plugin_reproduces_kanayama(const std::string& scenario) {
  const Scenario builtin = shipped_with_controller(
      scenario,
      "controller:\n  type: kanayama\n  period: 0.1\n  gains: {kx: 1.0, ky: 1.0, ktheta: 2.0}\n"
      "  limits: {v: 1.5, w: 1.5}\n");
  const Scenario plugin =
      shipped_with_controller(scenario, kanayama_plugin_block("{kx: 1.0, ky: 1.0, ktheta: 2.0}"));
  ASSERT_TRUE(plugin.controller.plugin);
  EXPECT_EQ(controller_name(plugin.controller), "kanayama_plugin");
  const RunOutcome a = execute_run(builtin, {});
  const RunOutcome b = execute_run(plugin, {});
  EXPECT_EQ(a.result.status, b.result.status);
  EXPECT_EQ(a.result.steps, b.result.steps);
  const auto va = metric_values(a.metrics);
  const auto vb = metric_values(b.metrics);
  ASSERT_EQ(va.size(), vb.size());
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < va.size(); ++i) {
    EXPECT_NEAR(va[i].second, vb[i].second, 1e-9) << va[i].first;
    largest_difference = std::max(largest_difference, std::abs(va[i].second - vb[i].second));
  }
  std::printf(
      "%s: rms position error %.6g m (built-in) and %.6g m (plugin); largest metric "
      "difference %.3g\n",
      scenario.c_str(), a.metrics.rms_position_error_m, b.metrics.rms_position_error_m,
      largest_difference);
}

TEST(ControllerPlugin, AKanayamaPluginReproducesTheBuiltInOnTheKinematicComparison) {
  expect_plugin_reproduces_kanayama("compare_controllers.yaml");
}

TEST(ControllerPlugin, AKanayamaPluginReproducesTheBuiltInOnThePhysicsComparison) {
  expect_plugin_reproduces_kanayama("compare_controllers_physics.yaml");
}

bool still_loaded(const fs::path& library) {
  void* handle = dlopen(fs::absolute(library).c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

TEST(ControllerPluginLibrary, StaysLoadedWhileALawItMadeLives) {
  ASSERT_FALSE(still_loaded(kKanayamaPlugin));
  auto library = ControllerPluginLibrary::open(kKanayamaPlugin);
  EXPECT_EQ(library->class_name(), "KanayamaPlugin");
  ParameterValues gains;
  gains.set("kx", 1.0);
  gains.set("ky", 1.0);
  gains.set("ktheta", 2.0);
  std::unique_ptr<TrackingController> law = library->make(gains);
  library.reset();
  ASSERT_TRUE(still_loaded(kKanayamaPlugin));
  // On the reference, 1 m behind it: v = v_r + kx e_x = 1 + 1 = 2 m/s, w = w_r = 0.5.
  ReferenceSample reference;
  reference.pose = {1.0, 0.0, 0.0};
  reference.u_r = 1.0;
  reference.w_r = 0.5;
  const ControllerOutput out = law->update(reference, Pose2{0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(out.command.v, 2.0);
  EXPECT_DOUBLE_EQ(out.command.w, 0.5);
  EXPECT_EQ(law->name(), "kanayama_plugin");
  law.reset();
  EXPECT_FALSE(still_loaded(kKanayamaPlugin));
}

TEST(ControllerPluginLibrary, ScenarioCopiesShareOneLoadedLibrary) {
  const Scenario a = shipped_with_controller(
      "compare_controllers.yaml", kanayama_plugin_block("{kx: 1.0, ky: 1.0, ktheta: 2.0}"));
  {
    const Scenario b = a;  // compare and sweeps copy scenarios
    EXPECT_EQ(a.controller.plugin->loaded, b.controller.plugin->loaded);
  }
  EXPECT_TRUE(still_loaded(kKanayamaPlugin));
}

std::string load_error(const fs::path& library) {
  try {
    ControllerPluginLibrary::open(library);
  } catch (const PluginLoadError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(ControllerPluginLibrary, RefusesALibraryWithoutTheEntrySymbol) {
  EXPECT_EQ(load_error(kNoEntryPlugin),
            "not a wmrsim controller plugin: it has no symbol wmrsim_controller_plugin (add "
            "WMRSIM_CONTROLLER_PLUGIN(YourLaw) to its source)");
}

TEST(ControllerPluginLibrary, RefusesAnotherAbiVersion) {
  EXPECT_EQ(load_error(kWrongAbiPlugin),
            "built for controller plugin ABI version 999, this wmrsim loads version 1: rebuild "
            "it against this wmrsim's <wmrsim/controller_plugin.h>");
  EXPECT_FALSE(still_loaded(kWrongAbiPlugin));
}

TEST(ControllerPluginLibrary, RefusesAFileThatIsNoSharedLibrary) {
  const fs::path fake = fs::path(::testing::TempDir()) / "not_a_library.so";
  std::ofstream(fake) << std::string(200, 'x');
  EXPECT_EQ(load_error(fake),
            "cannot load it: " + fs::absolute(fake).string() + ": invalid ELF header");
}

TEST(ControllerPluginLibrary, TheConstructorsThrowReachesTheCaller) {
  auto library = ControllerPluginLibrary::open(kKanayamaPlugin);
  ParameterValues gains;
  gains.set("kx", 1.0);
  try {
    library->make(gains);
    FAIL() << "a law without ky was built";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "parameter ky is not set");
  }
}

TEST(ControllerPlugin, AnUpdateThatThrowsEndsTheRunWithAControllerError) {
  const Scenario s = shipped_with_controller(
      "compare_controllers.yaml",
      "controller:\n  type: plugin\n  period: 0.1\n  library: " + kThrowingPlugin.string() + "\n");
  // The third call, at step 200 (control every 100 steps of 1 ms).
  try {
    execute_run(s, {});
    FAIL() << "the run went on";
  } catch (const ControllerError& e) {
    EXPECT_STREQ(
        e.what(),
        "controller thrower failed at step 200 (t = 0.200000 s): no solution for this pose");
  }
}

TEST(ControllerPlugin, AThrowThatIsNoStdExceptionBecomesOne) {
  const Scenario s = shipped_with_controller(
      "compare_controllers.yaml",
      "controller:\n  type: plugin\n  period: 0.1\n  library: " + kThrowingPlugin.string() +
          "\n  parameters: {fail_at: 1, non_standard: 1}\n");
  try {
    execute_run(s, {});
    FAIL() << "the run went on";
  } catch (const ControllerError& e) {
    EXPECT_STREQ(e.what(),
                 "controller thrower failed at step 0 (t = 0.000000 s): the plugin's update() "
                 "threw something that is not a std::exception");
  }
}

}  // namespace
}  // namespace wmr
