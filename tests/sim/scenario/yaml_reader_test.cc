// Tests the strict YAML reader: YamlMap's required/optional/finish and duplicate-key
// checks, each value converter's accepted and rejected forms, and that every error
// is an InputError "FILE:LINE:COL: key.path: what (got X)" whose located parts match.
#include "sim/scenario/yaml_reader.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sim/io/input_error.h"

namespace wmr {
namespace {

const std::filesystem::path kFile = "f.yaml";

// The error `action` throws: its whole message and its located parts.
struct Caught {
  std::string what;
  std::optional<InputLocation> where;
};
Caught error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return {e.what(), e.location()};
  }
  return {"no error", std::nullopt};
}

// Checks every part of a located error and that the message is assembled from them.
void expect_location(const Caught& caught, int line, int column, const std::string& key_path,
                     const std::string& message, const std::optional<std::string>& value) {
  ASSERT_TRUE(caught.where.has_value()) << caught.what;
  const InputLocation& where = *caught.where;
  EXPECT_EQ(where.file, kFile);
  EXPECT_EQ(where.line, line);
  EXPECT_EQ(where.column, column);
  EXPECT_EQ(where.key_path, key_path);
  EXPECT_EQ(where.message, message);
  EXPECT_EQ(where.value, value);
}

YAML::Node parse(const std::string& text) { return parse_yaml(text, kFile); }

TEST(YamlMap, RequiredAndOptionalReturnTheValue) {
  const YAML::Node doc = parse("a: 1\nb: two\n");
  YamlMap map(doc, "", kFile);
  EXPECT_TRUE(map.has("a"));
  EXPECT_FALSE(map.has("c"));
  EXPECT_EQ(map.required("a").Scalar(), "1");
  const std::optional<YAML::Node> b = map.optional("b");
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->Scalar(), "two");
  EXPECT_FALSE(map.optional("c").has_value());
  EXPECT_NO_THROW(map.finish());  // every key present was read
}

TEST(YamlMap, MissingRequiredKeyIsPlacedAtItsMap) {
  // The root map starts at 1:1; the nested block map "physics" at its first key,
  // "gravity" on line 3, column 3. The "got" names what was there instead: the map without it.
  const YAML::Node doc = parse("name: t\nphysics:\n  gravity: 9.8\n");
  YamlMap root(doc, "", kFile);
  const Caught at_root = error_of([&] { root.required("duration"); });
  EXPECT_EQ(at_root.what, "f.yaml:1:1: duration: missing required key (got a document without it)");
  expect_location(at_root, 1, 1, "duration", "missing required key", "a document without it");

  YamlMap physics(root.required("physics"), root.path_of("physics"), kFile);
  const Caught nested = error_of([&] { physics.required("dt"); });
  EXPECT_EQ(nested.what, "f.yaml:3:3: physics.dt: missing required key (got physics without it)");
  expect_location(nested, 3, 3, "physics.dt", "missing required key", "physics without it");
}

TEST(YamlMap, FinishRejectsAKeyNobodyAskedFor) {
  // Keys asked for (read or not) are the allowed ones, listed in sorted order.
  const YAML::Node doc = parse("name: t\nmode: kinematic\nextra: 3\n");
  YamlMap map(doc, "", kFile);
  map.required("name");
  map.optional("mode");
  map.optional("duration");  // asked for, absent: allowed but not an error
  const Caught caught = error_of([&] { map.finish(); });
  EXPECT_EQ(caught.what,
            "f.yaml:3:1: extra: unknown key, expected one of duration, mode, name (got extra)");
  expect_location(caught, 3, 1, "extra", "unknown key, expected one of duration, mode, name",
                  "extra");
}

TEST(YamlMap, FinishWithNothingAskedNamesNoAlternatives) {
  const YAML::Node doc = parse("physics: {dt: 0.001}\n");
  YamlMap root(doc, "", kFile);
  YamlMap physics(root.required("physics"), "physics", kFile);
  const Caught caught = error_of([&] { physics.finish(); });
  // The flow map opens at column 10; its key "dt" at column 11.
  EXPECT_EQ(caught.what, "f.yaml:1:11: physics.dt: unknown key (got dt)");
}

TEST(YamlMap, RejectsDuplicateKeys) {
  const Caught caught = error_of([&] { YamlMap(parse("a: 1\nb: 2\na: 3\n"), "", kFile); });
  EXPECT_EQ(caught.what, "f.yaml:3:1: a: duplicate key (got a)");
  expect_location(caught, 3, 1, "a", "duplicate key", "a");

  const YAML::Node nested = parse("gains:\n  h1: 1\n  h1: 2\n");
  const Caught in_nested = error_of([&] { YamlMap(nested["gains"], "gains", kFile); });
  EXPECT_EQ(in_nested.what, "f.yaml:3:3: gains.h1: duplicate key (got h1)");
}

TEST(YamlMap, RejectsANonMapAndNonScalarKeys) {
  const YAML::Node doc = parse("physics: 3\n");
  const Caught scalar = error_of([&] { YamlMap(doc["physics"], "physics", kFile); });
  EXPECT_EQ(scalar.what, "f.yaml:1:10: physics: expected a map (got 3)");
  expect_location(scalar, 1, 10, "physics", "expected a map", "3");

  const Caught key = error_of([&] { YamlMap(parse("? [1, 2]\n: x\n"), "", kFile); });
  EXPECT_EQ(key.what, "f.yaml:1:3: (document): keys must be plain names (got [1, 2])");
}

TEST(YamlMap, PathOfJoinsWithDots) {
  const YAML::Node doc = parse("a: {b: 1}\n");
  EXPECT_EQ(YamlMap(doc, "", kFile).path_of("a"), "a");
  EXPECT_EQ(YamlMap(doc["a"], "x.a", kFile).path_of("b"), "x.a.b");
}

TEST(AsFiniteNumber, ReadsNumbers) {
  EXPECT_EQ(as_finite_number(kFile, parse("1.5"), "v"), 1.5);
  EXPECT_EQ(as_finite_number(kFile, parse("-2e-3"), "v"), -2e-3);
  EXPECT_EQ(as_finite_number(kFile, parse("7"), "v"), 7.0);
  EXPECT_EQ(as_finite_number(kFile, parse("1.7976931348623157e308"), "v"),
            std::numeric_limits<double>::max());
}

TEST(AsFiniteNumber, NamesWhatIsWrong) {
  const YAML::Node doc = parse("dt: 1e400\nv: .inf\nw: -.inf\nn: .nan\nt: fast\nl: [1, 2]\nz: ~\n");
  const Caught huge = error_of([&] { as_finite_number(kFile, doc["dt"], "physics.dt"); });
  EXPECT_EQ(huge.what, "f.yaml:1:5: physics.dt: number out of range (got 1e400)");
  expect_location(huge, 1, 5, "physics.dt", "number out of range", "1e400");
  EXPECT_EQ(error_of([&] { as_finite_number(kFile, doc["v"], "v"); }).what,
            "f.yaml:2:4: v: must be finite (got .inf)");
  EXPECT_EQ(error_of([&] { as_finite_number(kFile, doc["w"], "w"); }).what,
            "f.yaml:3:4: w: must be finite (got -.inf)");
  EXPECT_EQ(error_of([&] { as_finite_number(kFile, doc["n"], "n"); }).what,
            "f.yaml:4:4: n: must be finite (got .nan)");
  EXPECT_EQ(error_of([&] { as_finite_number(kFile, doc["t"], "t"); }).what,
            "f.yaml:5:4: t: expected a number (got fast)");
  EXPECT_EQ(error_of([&] { as_finite_number(kFile, doc["l"], "l"); }).what,
            "f.yaml:6:4: l: expected a number (got [1, 2])");
  EXPECT_EQ(error_of([&] { as_finite_number(kFile, doc["z"], "z"); }).what,
            "f.yaml:7:4: z: expected a number (got null)");
}

TEST(AsInteger, ReadsWholeNumbersOnly) {
  const YAML::Node doc = parse("a: 42\nb: -7\nc: 4.5\nd: {x: 1}\ne: 99999999999999999999\n");
  EXPECT_EQ(as_integer(kFile, doc["a"], "a"), 42);
  EXPECT_EQ(as_integer(kFile, doc["b"], "b"), -7);
  const Caught fraction = error_of([&] { as_integer(kFile, doc["c"], "seed"); });
  EXPECT_EQ(fraction.what, "f.yaml:3:4: seed: expected an integer (got 4.5)");
  expect_location(fraction, 3, 4, "seed", "expected an integer", "4.5");
  EXPECT_EQ(error_of([&] { as_integer(kFile, doc["d"], "d"); }).what,
            "f.yaml:4:4: d: expected an integer (got a map)");
  // Above 2^63 - 1: not representable, so not an integer here.
  EXPECT_EQ(error_of([&] { as_integer(kFile, doc["e"], "e"); }).what,
            "f.yaml:5:4: e: expected an integer (got 99999999999999999999)");
}

TEST(AsBool, ReadsTrueAndFalse) {
  const YAML::Node doc = parse("a: true\nb: false\nc: maybe\nd: 1\ne: [true]\n");
  EXPECT_TRUE(as_bool(kFile, doc["a"], "a"));
  EXPECT_FALSE(as_bool(kFile, doc["b"], "b"));
  const Caught maybe = error_of([&] { as_bool(kFile, doc["c"], "render.enabled"); });
  EXPECT_EQ(maybe.what, "f.yaml:3:4: render.enabled: expected true or false (got maybe)");
  expect_location(maybe, 3, 4, "render.enabled", "expected true or false", "maybe");
  EXPECT_EQ(error_of([&] { as_bool(kFile, doc["d"], "d"); }).what,
            "f.yaml:4:4: d: expected true or false (got 1)");
  EXPECT_EQ(error_of([&] { as_bool(kFile, doc["e"], "e"); }).what,
            "f.yaml:5:4: e: expected true or false (got [true])");
}

TEST(AsChoice, ReturnsTheIndexOfTheChoice) {
  const std::vector<std::string> modes = {"kinematic", "physics"};
  const YAML::Node doc = parse("a: physics\nb: fly\nc: [physics]\n");
  EXPECT_EQ(as_choice(kFile, doc["a"], "mode", modes), 1u);
  const Caught bad = error_of([&] { as_choice(kFile, doc["b"], "mode", modes); });
  EXPECT_EQ(bad.what, "f.yaml:2:4: mode: expected one of kinematic, physics (got fly)");
  expect_location(bad, 2, 4, "mode", "expected one of kinematic, physics", "fly");
  EXPECT_EQ(error_of([&] { as_choice(kFile, doc["c"], "mode", modes); }).what,
            "f.yaml:3:4: mode: expected one of kinematic, physics (got [physics])");
}

TEST(AsNumberList, ReadsExactlyTheGivenCount) {
  const YAML::Node doc = parse("p: [1.0, -0.5, 0.25]\nq: [1.0, 2.0]\nr: [1.0, x, 2.0]\ns: 3\n");
  EXPECT_EQ(as_number_list(kFile, doc["p"], "p", 3), (std::vector<double>{1.0, -0.5, 0.25}));
  const Caught short_list = error_of([&] { as_number_list(kFile, doc["q"], "initial_pose", 3); });
  EXPECT_EQ(short_list.what,
            "f.yaml:2:4: initial_pose: expected a list of 3 numbers (got [1.0, 2.0])");
  expect_location(short_list, 2, 4, "initial_pose", "expected a list of 3 numbers", "[1.0, 2.0]");
  // A bad element is placed at itself, with its index in the key path.
  const Caught element = error_of([&] { as_number_list(kFile, doc["r"], "initial_pose", 3); });
  EXPECT_EQ(element.what, "f.yaml:3:10: initial_pose[1]: expected a number (got x)");
  expect_location(element, 3, 10, "initial_pose[1]", "expected a number", "x");
  EXPECT_EQ(error_of([&] { as_number_list(kFile, doc["s"], "s", 3); }).what,
            "f.yaml:4:4: s: expected a list of 3 numbers (got 3)");
}

TEST(ShownValue, ShortListsAsWrittenLongOnesByCount) {
  const YAML::Node doc = parse("a: [1, 2, 3, 4, 5, 6, 7, 8, 9]\nb: [[1], 2]\nc: ''\n");
  EXPECT_EQ(shown_value(doc["a"]), "a sequence of 9");
  EXPECT_EQ(shown_value(doc["b"]), "a sequence");
  EXPECT_EQ(shown_value(doc["c"]), "an empty string");
  EXPECT_EQ(shown_value(YAML::Node()), "null");  // a default node is a null one
  EXPECT_EQ(shown_value(YAML::Node(YAML::NodeType::Undefined)), "nothing");
}

TEST(AsPlainName, AcceptsNamesThatCanBeFolders) {
  const YAML::Node doc = parse("a: run_1\nb: a/b\nc: 'a\\b'\nd: '.'\ne: '..'\nf: ''\ng: .hidden\n");
  EXPECT_EQ(as_plain_name(kFile, doc["a"], "name"), "run_1");
  EXPECT_EQ(as_plain_name(kFile, doc["g"], "name"), ".hidden");  // only . and .. are special
  const Caught slash = error_of([&] { as_plain_name(kFile, doc["b"], "name"); });
  EXPECT_EQ(slash.what,
            "f.yaml:2:4: name: must be a plain name (it names the output folder) (got a/b)");
  expect_location(slash, 2, 4, "name", "must be a plain name (it names the output folder)", "a/b");
  EXPECT_EQ(error_of([&] { as_plain_name(kFile, doc["c"], "name"); }).where->value, "a\\b");
  EXPECT_EQ(error_of([&] { as_plain_name(kFile, doc["d"], "name"); }).where->value, ".");
  EXPECT_EQ(error_of([&] { as_plain_name(kFile, doc["e"], "name"); }).where->value, "..");
  EXPECT_EQ(error_of([&] { as_plain_name(kFile, doc["f"], "name"); }).what,
            "f.yaml:6:4: name: expected a string (got an empty string)");
}

TEST(ParseYamlDocument, RejectsAnEmptyDocument) {
  // Empty, comments only, or an explicit null: each is "an empty document" at 1:1.
  for (const std::string text : {"", "# just a comment\n", "~\n"}) {
    const Caught caught = error_of([&] { parse_yaml_document(text, kFile, "scenario"); });
    EXPECT_EQ(caught.what,
              "f.yaml:1:1: (document): expected a map of scenario keys (got an empty document)")
        << "'" << text << "'";
    expect_location(caught, 1, 1, "", "expected a map of scenario keys", "an empty document");
  }
  EXPECT_TRUE(parse_yaml_document("a: 1\n", kFile, "sweep").IsMap());
}

TEST(ParseYaml, SyntaxAndEncodingErrorsAreLocated) {
  // An unclosed flow sequence: yaml-cpp reports it where the document ends.
  const Caught syntax = error_of([&] { parse_yaml("a: [1, 2\n", kFile); });
  ASSERT_TRUE(syntax.where.has_value()) << syntax.what;
  EXPECT_EQ(syntax.where->key_path, "yaml");
  EXPECT_GE(syntax.where->line, 1);
  EXPECT_EQ(syntax.what.rfind("f.yaml:", 0), 0u) << syntax.what;
  // Byte 0xFF at line 2, column 4 (after "b: ").
  const Caught bad_byte = error_of([&] { parse_yaml("a: 1\nb: \xFF\n", kFile); });
  EXPECT_EQ(bad_byte.what, "f.yaml:2:4: yaml: not valid UTF-8 (got byte 0xFF)");
  expect_location(bad_byte, 2, 4, "yaml", "not valid UTF-8", "byte 0xFF");
}

}  // namespace
}  // namespace wmr
