// Tests the declared scenario schema: the key-path check sweeps use, and that the
// loader's strictness and defaults come from the declarations.
#include "sim/scenario/schema.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/controller_registry.h"
#include "sim/scenario/trajectory_registry.h"

namespace wmr {
namespace {

std::optional<KeyPathProblem> problem(const std::vector<std::string>& path) {
  return scenario_key_problem(path);
}

TEST(ScenarioKeyPath, AcceptsDeclaredKeysOfEverySection) {
  for (const std::vector<std::string>& path : std::vector<std::vector<std::string>>{
           {"duration"},
           {"physics"},
           {"physics", "ground_friction"},
           {"physics", "friction_patches"},
           {"physics", "friction_patches", "0"},
           {"physics", "friction_patches", "2", "friction"},
           {"initial_pose", "1"},
           {"controller", "gains", "h1"},
           {"controller", "gains", "ktheta"},  // declared by kanayama
           {"controller", "limits", "wheel"},
           {"controller", "library"},
           {"controller", "parameters"},
           {"controller", "parameters", "any_name"},  // a plugin's: free names
           {"trajectory", "angular_speed"},
           {"trajectory", "start", "2"},
           {"trajectory", "file"},    // declared by csv
           {"trajectory", "points"},  // declared by waypoints
           {"trajectory", "speed"},   // declared by line, circle and waypoints
           {"payload", "inertia", "0"},
           {"expect", "rms_position_error_m", "max"},
           {"render", "camera_position", "2"}}) {
    const auto p = problem(path);
    EXPECT_FALSE(p) << path.front() << "...: " << (p ? p->message : "");
  }
}

TEST(ScenarioKeyPath, NamesTheFirstWrongComponent) {
  const auto typo = problem({"physics", "ground_frction"});
  ASSERT_TRUE(typo);
  EXPECT_EQ(typo->message,
            "unknown key, expected one of collision, dt, friction_patches, ground_friction, "
            "link_friction");
  EXPECT_EQ(typo->component, "ground_frction");

  const auto metric = problem({"expect", "rms_error", "max"});
  ASSERT_TRUE(metric);
  EXPECT_EQ(metric->message.rfind("unknown metric, expected one of ", 0), 0u);
  EXPECT_EQ(metric->component, "rms_error");

  const auto bound = problem({"expect", "rms_position_error_m", "maximum"});
  ASSERT_TRUE(bound);
  EXPECT_EQ(bound->message, "unknown key, expected one of max, min");

  // initial_pose has three entries: index 3 is out, and a number has no keys.
  const auto index = problem({"initial_pose", "3"});
  ASSERT_TRUE(index);
  EXPECT_EQ(index->message, "expected an index below 3 into initial_pose");
  const auto below = problem({"initial_pose", "0", "x"});
  ASSERT_TRUE(below);
  EXPECT_EQ(below->component, "x");
  const auto scalar = problem({"duration", "x"});
  ASSERT_TRUE(scalar);
  EXPECT_EQ(scalar->message, "duration is a number, not a map");
  // A file or a list of points is set whole.
  const auto file = problem({"trajectory", "file", "0"});
  ASSERT_TRUE(file);
  EXPECT_EQ(file->message, "file is a file, not a map");
  const auto point = problem({"trajectory", "points", "1"});
  ASSERT_TRUE(point);
  EXPECT_EQ(point->message, "points is a list of [x, y], not a map");
}

TEST(ScenarioKeyPath, APluginParameterIsANumber) {
  const auto below = problem({"controller", "parameters", "kx", "y"});
  ASSERT_TRUE(below);
  EXPECT_EQ(below->message, "kx is a number, not a map");
  EXPECT_EQ(below->component, "y");
  // Free names only below parameters: the other sections stay strict.
  const auto typo = problem({"controller", "parameter", "kx"});
  ASSERT_TRUE(typo);
  EXPECT_EQ(typo->message,
            "unknown key, expected one of class, gains, library, limits, module, parameters, "
            "period, type");
}

TEST(ScenarioSchema, PluginParametersAndRobotArgsAreTheSectionsOfFreeNames) {
  std::vector<std::string> open_sections;
  for (const SectionDoc& s : scenario_schema()) {
    if (!s.any_key) continue;
    open_sections.push_back(s.path);
    ASSERT_EQ(s.keys.size(), 1u);
    if (s.path == "controller.parameters") {
      EXPECT_EQ(s.variant, "plugin|python");
      EXPECT_EQ(s.keys.front().type, "number");
    } else {
      EXPECT_EQ(s.variant, "");
      EXPECT_EQ(s.keys.front().type, "number, string or boolean");
    }
  }
  EXPECT_EQ(open_sections, (std::vector<std::string>{"controller.parameters", "robot_args"}));
}

TEST(ScenarioSchema, EveryRegisteredLawAndPathHasItsOwnSection) {
  const std::vector<SectionDoc> sections = scenario_schema();
  const auto count = [&](const std::string& path) {
    std::size_t n = 0;
    for (const SectionDoc& s : sections) {
      if (s.path == path && !s.variant.empty()) ++n;
    }
    return n;
  };
  EXPECT_EQ(count("controller.gains"), controller_registry().entries().size());
  EXPECT_EQ(count("trajectory"), trajectory_registry().entries().size());
  for (const SectionDoc& s : sections) {
    for (const KeyDoc& k : s.keys) {
      EXPECT_FALSE(k.doc.empty()) << s.path << "." << k.name << " has no description";
      EXPECT_FALSE(k.default_text.empty()) << s.path << "." << k.name << " has no default";
    }
  }
}

TEST(BoundProblem, MessagesMatchTheBounds) {
  EXPECT_EQ(bound_problem(Bound::kPositive, 0.0), "must be > 0");
  EXPECT_EQ(bound_problem(Bound::kPositive, 1e-300), "");
  EXPECT_EQ(bound_problem(Bound::kNonNegative, -1e-300), "must be >= 0");
  EXPECT_EQ(bound_problem(Bound::kNonZero, 0.0), "must not be 0");
  EXPECT_EQ(bound_problem(Bound::kProbability, 1.0), "must be in [0, 1)");
  EXPECT_EQ(bound_problem(Bound::kProbability, 0.0), "");
  EXPECT_EQ(bound_problem(Bound::kAny, -1e300), "");
}

}  // namespace
}  // namespace wmr
