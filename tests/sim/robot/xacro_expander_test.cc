// Tests xacro expansion feature by feature on small documents, its exact FILE:LINE error
// messages, and that hostile input (a macro or include that never ends) stops with an error.
#include "sim/robot/xacro_expander.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/io/input_error.h"
#include "sim/robot/mesh_locator.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

const fs::path kPackageRoot = fs::path(WMRSIM_SOURCE_DIR) / "tests/data/robots/xacro";

class XacroExpander : public ::testing::Test {
 protected:
  // One folder per process and test: ctest runs this file's tests in parallel, and another
  // checkout's run may share TempDir; each writes robot.urdf.xacro of its own.
  fs::path dir() const {
    return fs::path(::testing::TempDir()) /
           ("xacro_expander_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir()); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir() / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path;
  }
  /// `body` inside a <robot> root that declares xacro, from line 2 on.
  static std::string robot(const std::string& body) {
    return "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n" + body +
           "\n</robot>\n";
  }
  XacroExpansion expand_file(const fs::path& file,
                             const std::map<std::string, std::string>& args = {}) {
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    MeshLocator packages({kPackageRoot}, file);
    return expand_xacro(text, file, args, packages);
  }
  /// The expansion of robot(body), printed compactly.
  std::string expand(const std::string& body, const std::map<std::string, std::string>& args = {}) {
    const XacroExpansion out = expand_file(write("robot.urdf.xacro", robot(body)), args);
    tinyxml2::XMLDocument document;
    EXPECT_EQ(document.Parse(out.xml.c_str()), tinyxml2::XML_SUCCESS) << out.xml;
    tinyxml2::XMLPrinter printer(nullptr, true);
    document.Print(&printer);
    return printer.CStr();
  }
  /// What expanding robot(body) throws.
  std::string error_of(const std::string& body,
                       const std::map<std::string, std::string>& args = {}) {
    try {
      expand(body, args);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  /// "FILE:LINE" of the main document robot(...) writes.
  std::string at(int line) const {
    return (dir() / "robot.urdf.xacro").string() + ":" + std::to_string(line);
  }
};

TEST_F(XacroExpander, PropertiesAreSubstitutedInAttributesAndText) {
  EXPECT_EQ(expand("<xacro:property name=\"r\" value=\"0.05\"/>\n"
                   "<link name=\"wheel\"><c radius=\"${r * 2}\">${r}</c></link>"),
            "<robot name=\"r\"><link name=\"wheel\"><c radius=\"0.1\">0.05</c></link></robot>");
  // Lazy, as xacro: a property may name one defined after it.
  EXPECT_EQ(expand("<xacro:property name=\"d\" value=\"${2 * r}\"/>\n"
                   "<xacro:property name=\"r\" value=\"0.25\"/><a d=\"${d}\"/>"),
            "<robot name=\"r\"><a d=\"0.5\"/></robot>");
  // Text around an expression stays; $$ writes a literal $ before { or (.
  EXPECT_EQ(expand("<xacro:property name=\"p\" value=\"left\"/>"
                   "<a n=\"${p}_wheel\" e=\"$${p} $$(arg x) $5\"/>"),
            "<robot name=\"r\"><a n=\"left_wheel\" e=\"${p} $(arg x) $5\"/></robot>");
  // default= sets a property only when it has none.
  EXPECT_EQ(
      expand("<xacro:property name=\"a\" value=\"1\"/>"
             "<xacro:property name=\"a\" default=\"2\"/><xacro:property name=\"b\" default=\"3\"/>"
             "<x a=\"${a}\" b=\"${b}\"/>"),
      "<robot name=\"r\"><x a=\"1\" b=\"3\"/></robot>");
}

TEST_F(XacroExpander, AMacroBodysPropertiesAreLocalUnlessScopedParentOrGlobal) {
  EXPECT_EQ(expand("<xacro:property name=\"x\" value=\"outer\"/>\n"
                   "<xacro:macro name=\"inner\" params=\"\">\n"
                   "  <xacro:property name=\"z\" value=\"${x}_global\" scope=\"global\"/>\n"
                   "</xacro:macro>\n"
                   "<xacro:macro name=\"m\" params=\"\">\n"
                   "  <xacro:property name=\"x\" value=\"inner\"/>\n"
                   "  <xacro:property name=\"y\" value=\"${x}_parent\" scope=\"parent\"/>\n"
                   "  <xacro:inner/>\n"
                   "  <in x=\"${x}\"/>\n"
                   "</xacro:macro>\n"
                   "<xacro:m/>\n"
                   "<out x=\"${x}\" y=\"${y}\" z=\"${z}\"/>"),
            // y and z are evaluated where they are set (x is "inner" there); x outside is
            // still "outer".
            "<robot name=\"r\"><in x=\"inner\"/><out x=\"outer\" y=\"inner_parent\" "
            "z=\"inner_global\"/></robot>");
}

TEST_F(XacroExpander, MacroParametersTakeDefaultsAndForwardFromTheCaller) {
  EXPECT_EQ(
      expand("<xacro:property name=\"side\" value=\"left\"/>\n"
             "<xacro:macro name=\"m\" params=\"a b:=2 side:=^ c:=^|3 d:=${a*10} "
             "e:='x y'\">\n"
             "  <p a=\"${a}\" b=\"${b}\" side=\"${side}\" c=\"${c}\" d=\"${d}\" e=\"${e}\"/>\n"
             "</xacro:macro>\n"
             "<xacro:m a=\"1\"/>\n"
             "<xacro:call macro=\"m\" a=\"4\" b=\"5\" side=\"right\" c=\"6\"/>"),
      // d's default names a: 1 * 10 and 4 * 10. The quoted default keeps its blank.
      "<robot name=\"r\"><p a=\"1\" b=\"2\" side=\"left\" c=\"3\" d=\"10\" e=\"x y\"/>"
      "<p a=\"4\" b=\"5\" side=\"right\" c=\"6\" d=\"40\" e=\"x y\"/></robot>");
  // A parameter is a number when its text is one: 0.1 + 0.1, not "0.10.1".
  EXPECT_EQ(expand("<xacro:macro name=\"m\" params=\"r\"><a d=\"${r + r}\"/></xacro:macro>"
                   "<xacro:m r=\"0.1\"/>"),
            "<robot name=\"r\"><a d=\"0.2\"/></robot>");
}

TEST_F(XacroExpander, BlockParametersInsertAnElementOrItsContent) {
  EXPECT_EQ(expand("<xacro:macro name=\"shape\" params=\"*origin **geometry\">\n"
                   "  <visual><xacro:insert_block name=\"origin\"/>"
                   "<geometry><xacro:insert_block name=\"geometry\"/></geometry></visual>\n"
                   "  <collision><xacro:insert_block name=\"origin\"/></collision>\n"
                   "</xacro:macro>\n"
                   "<xacro:property name=\"l\" value=\"0.3\"/>\n"
                   "<link name=\"a\"><xacro:shape>\n"
                   "  <origin xyz=\"0 0 ${l}\"/>\n"
                   "  <geometry><box size=\"${l} 1 1\"/><sphere radius=\"1\"/></geometry>\n"
                   "</xacro:shape></link>"),
            "<robot name=\"r\"><link name=\"a\"><visual><origin xyz=\"0 0 0.3\"/><geometry>"
            "<box size=\"0.3 1 1\"/><sphere radius=\"1\"/></geometry></visual><collision>"
            "<origin xyz=\"0 0 0.3\"/></collision></link></robot>");
  // A block property holds elements, inserted where named.
  EXPECT_EQ(expand("<xacro:property name=\"inertia\"><mass value=\"1\"/><i v=\"${v}\"/>"
                   "</xacro:property>\n"
                   "<xacro:property name=\"v\" value=\"2\"/>\n"
                   "<inertial><xacro:insert_block name=\"inertia\"/></inertial>"),
            "<robot name=\"r\"><inertial><mass value=\"1\"/><i v=\"2\"/></inertial></robot>");
}

TEST_F(XacroExpander, IfAndUnlessTakeTrueFalseOneOrZero) {
  EXPECT_EQ(expand("<xacro:property name=\"n\" value=\"2\"/>\n"
                   "<xacro:if value=\"true\"><a/></xacro:if>"
                   "<xacro:if value=\"0\"><b/></xacro:if>"
                   "<xacro:unless value=\"False\"><c/></xacro:unless>"
                   "<xacro:if value=\"${n > 1}\"><d/></xacro:if>"
                   "<xacro:unless value=\"${n == 2}\"><e/></xacro:unless>"
                   "<xacro:if value=\"1\"><f/></xacro:if>"),
            "<robot name=\"r\"><a/><c/><d/><f/></robot>");
  EXPECT_EQ(error_of("<xacro:property name=\"n\" value=\"2\"/>\n\n"
                     "<xacro:if value=\"${n}\"><a/></xacro:if>"),
            at(4) + ": <xacro:if value=\"${n}\">: value is 2, not a boolean (true, false, 1 or 0)");
  EXPECT_EQ(error_of("<xacro:unless value=\"maybe\"/>"),
            at(2) +
                ": <xacro:unless value=\"maybe\">: value is 'maybe', not a boolean (true, "
                "false, 1 or 0)");
}

TEST_F(XacroExpander, ArgsTakeTheCallersValueOrTheirDefault) {
  const std::string body =
      "<xacro:arg name=\"prefix\" default=\"robot1_\"/>\n"
      "<xacro:arg name=\"mass\" default=\"1.5\"/>\n"
      "<link name=\"$(arg prefix)base\"><m v=\"${2 * $(arg mass)}\"/></link>";
  EXPECT_EQ(expand(body),
            "<robot name=\"r\"><link name=\"robot1_base\"><m v=\"3.0\"/></link></robot>");
  EXPECT_EQ(expand(body, {{"prefix", ""}, {"mass", "2"}}),
            "<robot name=\"r\"><link name=\"base\"><m v=\"4\"/></link></robot>");
  EXPECT_EQ(error_of("<a v=\"$(arg missing)\"/>"),
            at(2) +
                ": $(arg missing): no arg 'missing' (declare <xacro:arg name=\"missing\" "
                "default=\"...\"/> or pass it)");
}

TEST_F(XacroExpander, SubstitutionArgsFindEnvOptenvAndDirname) {
  ::setenv("WMR_XACRO_TEST_VALUE", "from_env", 1);
  ::unsetenv("WMR_XACRO_TEST_UNSET");
  EXPECT_EQ(expand("<a f=\"$(find wmr_xacro_description)\" e=\"$(env WMR_XACRO_TEST_VALUE)\" "
                   "o=\"$(optenv WMR_XACRO_TEST_UNSET fall back)\" "
                   "p=\"$(optenv WMR_XACRO_TEST_VALUE x)\" d=\"$(dirname)\"/>"),
            "<robot name=\"r\"><a f=\"" + (kPackageRoot / "wmr_xacro_description").string() +
                "\" e=\"from_env\" o=\"fall back\" p=\"from_env\" d=\"" +
                fs::absolute(dir()).lexically_normal().string() + "\"/></robot>");
  // A substitution's body is evaluated first.
  EXPECT_EQ(expand("<xacro:property name=\"pkg\" value=\"wmr_xacro_description\"/>"
                   "<a f=\"$(find ${pkg})\"/>"),
            "<robot name=\"r\"><a f=\"" + (kPackageRoot / "wmr_xacro_description").string() +
                "\"/></robot>");
  EXPECT_EQ(error_of("<a f=\"$(find no_such_package)\"/>"),
            at(2) +
                ": $(find no_such_package): no package 'no_such_package' under the package "
                "roots (" +
                kPackageRoot.string() + ")");
  EXPECT_EQ(error_of("<a e=\"$(env WMR_XACRO_TEST_UNSET)\"/>"),
            at(2) +
                ": $(env WMR_XACRO_TEST_UNSET): environment variable 'WMR_XACRO_TEST_UNSET' "
                "is not set");
  EXPECT_EQ(error_of("<a e=\"$(eval 1 + 2)\"/>"),
            at(2) +
                ": $(eval 1 + 2): unsupported substitution 'eval' (arg, find, env, optenv, "
                "dirname)");
}

TEST_F(XacroExpander, IncludesAreRelativeToTheIncludingFileAndMayHaveANameSpace) {
  write("parts/wheel.xacro",
        "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
        "  <xacro:include filename=\"sizes.xacro\"/>\n"  // beside wheel.xacro
        "  <xacro:macro name=\"wheel\" params=\"side\"><link name=\"${side}_wheel\" "
        "r=\"${radius}\"/></xacro:macro>\n"
        "</robot>\n");
  write("parts/sizes.xacro",
        "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\">"
        "<xacro:property name=\"radius\" value=\"0.07\"/></robot>\n");
  EXPECT_EQ(expand("<xacro:include filename=\"parts/wheel.xacro\"/>\n"
                   "<xacro:wheel side=\"left\"/>\n"
                   "<xacro:include filename=\"parts/sizes.xacro\" ns=\"small\"/>\n"
                   "<a r=\"${small.radius * 2}\"/>"),
            "<robot name=\"r\"><link name=\"left_wheel\" r=\"0.07\"/><a r=\"0.14\"/></robot>");
  // A macro of a name space is called by its dotted name; its body sees the caller's
  // names (xacro's dynamic scoping), not the name space's.
  write("parts/caster.xacro",
        "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><xacro:macro name=\"caster\" "
        "params=\"r\"><link name=\"caster\" r=\"${r}\" m=\"${mass}\"/></xacro:macro></robot>\n");
  EXPECT_EQ(expand("<xacro:include filename=\"parts/caster.xacro\" ns=\"c\"/>\n"
                   "<xacro:property name=\"mass\" value=\"0.2\"/>\n"
                   "<xacro:c.caster r=\"0.03\"/>"),
            "<robot name=\"r\"><link name=\"caster\" r=\"0.03\" m=\"0.2\"/></robot>");
  // Through $(find): the test package's inertia macros.
  EXPECT_EQ(
      expand("<xacro:include filename=\"$(find wmr_xacro_description)/urdf/inertia.xacro\"/>"
             "<xacro:sphere_inertia m=\"0.2\" r=\"0.03\"/>"),
      // 2 m r^2 / 5 = 2 * 0.2 * 0.0009 / 5 = 7.2e-05 (Python prints 7.199999999999999e-05: 0.00036
      // / 5 rounds down)
      "<robot name=\"r\"><mass value=\"0.2\"/><inertia ixx=\"7.199999999999999e-05\" ixy=\"0\" "
      "ixz=\"0\" iyy=\"7.199999999999999e-05\" iyz=\"0\" izz=\"7.199999999999999e-05\"/></robot>");
}

TEST_F(XacroExpander, ElementAndAttributeNameWhatTheyMake) {
  EXPECT_EQ(
      expand("<xacro:property name=\"tag\" value=\"gazebo\"/>\n"
             "<xacro:element xacro:name=\"${tag}\" reference=\"${tag}_link\">"
             "<mu1><xacro:attribute name=\"value\" value=\"${0.5 + 0.5}\"/></mu1>"
             "</xacro:element>"),
      "<robot name=\"r\"><gazebo reference=\"gazebo_link\"><mu1 value=\"1.0\"/></gazebo></robot>");
}

TEST_F(XacroExpander, LoadYamlGivesDictsListsAndTypedScalars) {
  write("config/robot.yaml",
        "wheel: {radius: 0.1, names: [left, right], count: 2, quoted: '3', flag: true}\n"
        "angle: !degrees 90\n");
  EXPECT_EQ(expand("<xacro:property name=\"c\" value=\"${load_yaml('config/robot.yaml')}\"/>\n"
                   "<a r=\"${c.wheel.radius * c['wheel']['count']}\" n=\"${c.wheel.names[1]}\" "
                   "q=\"${c.wheel.quoted + 'x'}\" f=\"${c.wheel.flag}\" g=\"${c.angle}\"/>"),
            // 0.1 * 2; '3' stays text; !degrees 90 is pi / 2.
            "<robot name=\"r\"><a r=\"0.2\" n=\"right\" q=\"3x\" f=\"True\" "
            "g=\"1.5707963267948966\"/></robot>");
}

TEST_F(XacroExpander, TheNamespaceDeclarationAndCommentsAreDropped) {
  const XacroExpansion out =
      expand_file(write("plain.urdf",
                        "<?xml version=\"1.0\"?>\n<!-- c -->\n<robot name=\"p\" "
                        "xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><!-- d --><link name=\"a\"/>"
                        "</robot>\n"));
  EXPECT_EQ(out.xml, "<robot name=\"p\">\n    <link name=\"a\"/>\n</robot>\n");
  // Each output line names the line it was written at.
  const std::string file = (dir() / "plain.urdf").string();
  EXPECT_EQ(out.line_origins, (std::vector<std::string>{file + ":3", file + ":3", file + ":3"}));
}

TEST_F(XacroExpander, ErrorsNameTheFileTheLineAndTheExpression) {
  EXPECT_EQ(error_of("<link name=\"a\">\n"
                     "  <cylinder radius=\"${wheel_radius * 2}\"/>\n"
                     "</link>"),
            at(3) + ": ${wheel_radius * 2}: no property 'wheel_radius'");
  // An attribute on its own line is reported there.
  EXPECT_EQ(error_of("<link name=\"a\"\n      mass=\"${1 / 0}\"/>"),
            at(3) + ": ${1 / 0}: division by zero");
  EXPECT_EQ(error_of("<a>${(1 + }</a>"), at(2) + ": ${(1 + }: syntax error: unexpected end");
  EXPECT_EQ(error_of("<a b=\"${x\"/>"), at(2) + ": ${x: '${' without its '}'");
  EXPECT_EQ(error_of("<xacro:nope a=\"1\"/>"), at(2) + ": <xacro:nope>: no macro 'nope'");
  EXPECT_EQ(error_of("<xacro:property value=\"1\"/>"),
            at(2) + ": <xacro:property value=\"1\">: missing name=\"...\"");
  EXPECT_EQ(error_of("<xacro:property name=\"a\" value=\"1\" remove=\"true\"/>"),
            at(2) +
                ": <xacro:property name=\"a\" value=\"1\" remove=\"true\">: unsupported "
                "attribute 'remove'");
  EXPECT_EQ(error_of("<xacro:property name=\"a\" value=\"${b}\"/>\n"
                     "<xacro:property name=\"b\" value=\"${a}\"/>\n<x v=\"${a}\"/>"),
            at(2) + ": property 'a' is defined in terms of itself: ${b}");
  EXPECT_EQ(error_of("<xacro:insert_block name=\"nothing\"/>"),
            at(2) + ": <xacro:insert_block name=\"nothing\">: no block 'nothing'");
}

TEST_F(XacroExpander, MacroErrorsNameTheBodyLineAndTheCall) {
  const std::string macro =
      "<xacro:macro name=\"wheel\" params=\"side radius *origin\">\n"
      "  <link name=\"${side}\" r=\"${radius * scale}\"/>\n"
      "</xacro:macro>\n";
  EXPECT_EQ(error_of(macro + "<xacro:wheel side=\"l\" radius=\"1\"><origin/></xacro:wheel>"),
            at(3) + ": ${radius * scale}: no property 'scale' (in macro 'wheel' called at " +
                at(5) + ")");
  EXPECT_EQ(error_of(macro + "<xacro:wheel side=\"l\"><origin/></xacro:wheel>"),
            at(5) + ": <xacro:wheel>: macro 'wheel' needs parameter 'radius'");
  EXPECT_EQ(error_of(macro + "<xacro:wheel side=\"l\" radius=\"1\" size=\"2\"/>"),
            at(5) + ": <xacro:wheel>: macro 'wheel' has no parameter 'size'");
  EXPECT_EQ(error_of(macro + "<xacro:wheel side=\"l\" radius=\"1\"/>"),
            at(5) +
                ": <xacro:wheel>: macro 'wheel' expects a block for '*origin' (not enough "
                "child elements)");
  EXPECT_EQ(
      error_of(macro + "<xacro:wheel side=\"l\" radius=\"1\"><origin/><extra/></xacro:wheel>"),
      at(5) +
          ": <xacro:wheel>: macro 'wheel': unused block <extra> (more child elements "
          "than block parameters)");
  EXPECT_EQ(error_of("<xacro:macro name=\"m\" params=\"*b:=1\"/>"),
            at(2) +
                ": <xacro:macro name=\"m\" params=\"*b:=1\">: params: block parameter 'b' "
                "cannot have a default");
}

TEST_F(XacroExpander, AnIncludedFileReportsItsOwnFileAndLine) {
  const fs::path part = write("part.xacro",
                              "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
                              "\n"
                              "  <link name=\"${missing_name}\"/>\n"
                              "</robot>\n");
  EXPECT_EQ(error_of("<xacro:include filename=\"part.xacro\"/>"),
            part.string() + ":3: ${missing_name}: no property 'missing_name'");
  write("broken.xacro", "<robot>\n<link>\n</robot>\n");
  EXPECT_EQ(
      error_of("<xacro:include filename=\"broken.xacro\"/>"),
      at(2) + ": <xacro:include>: " + (dir() / "broken.xacro").string() +
          ":2: invalid XML: XML_ERROR_MISMATCHED_ELEMENT");  // tinyxml2 names the unclosed <link>
  EXPECT_EQ(error_of("<xacro:include filename=\"absent.xacro\"/>"),
            at(2) + ": <xacro:include filename=\"absent.xacro\">: no such file: " +
                (dir() / "absent.xacro").string());
}

TEST_F(XacroExpander, FilesOutsideTheRobotsFolderAndPackagesAreNotRead) {
  // /etc/hostname lies outside the robot's folder, its package and the package roots.
  if (!fs::exists("/etc/hostname")) GTEST_SKIP() << "no /etc/hostname";
  EXPECT_EQ(error_of("<xacro:include filename=\"/etc/hostname\"/>"),
            at(2) +
                ": <xacro:include filename=\"/etc/hostname\">: outside the robot's folder, "
                "its package and the package roots: /etc/hostname");
  EXPECT_EQ(error_of("<a v=\"${load_yaml('/etc/hostname')}\"/>"),
            at(2) +
                ": load_yaml('/etc/hostname'): outside the robot's folder, its package and "
                "the package roots: /etc/hostname");
}

TEST_F(XacroExpander, RecursionIsBoundedNotEndless) {
  // A macro that calls itself: an error at the depth limit, not a hang or a crash.
  EXPECT_EQ(error_of("<xacro:macro name=\"loop\" params=\"\"><a/><xacro:loop/></xacro:macro>\n"
                     "<xacro:loop/>"),
            at(2) +
                ": <xacro:loop>: macro calls nested deeper than 100 (a macro that calls "
                "itself?) (in macro 'loop' called at " +
                at(2) + ")");
  // One that calls itself twice within the depth limit would take 2^60 calls: the step
  // limit ends it.
  const std::string doubling =
      "<xacro:macro name=\"twice\" params=\"n\"><xacro:if value=\"${n > 0}\">"
      "<xacro:twice n=\"${n - 1}\"/><xacro:twice n=\"${n - 1}\"/></xacro:if></xacro:macro>\n"
      "<xacro:twice n=\"60\"/>";
  EXPECT_NE(error_of(doubling).find("more than 2000000 xacro steps"), std::string::npos);
  // A file that includes itself.
  write("self.xacro",
        "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n"
        "<xacro:include filename=\"self.xacro\"/></robot>\n");
  EXPECT_EQ(error_of("<xacro:include filename=\"self.xacro\"/>"),
            (dir() / "self.xacro").string() +
                ":2: <xacro:include filename=\"self.xacro\">: includes nested deeper than 32 (a "
                "file that includes itself?)");
  // Text that doubles at each level is stopped by the size limit of a value.
  std::string doubling_text = "<xacro:property name=\"p0\" value=\"xxxxxxxxxxxxxxxx\"/>\n";
  for (int i = 1; i <= 30; ++i) {
    doubling_text += "<xacro:property name=\"p" + std::to_string(i) + "\" value=\"${p" +
                     std::to_string(i - 1) + "}${p" + std::to_string(i - 1) + "}\"/>\n";
  }
  doubling_text += "<a v=\"${p30}\"/>";
  EXPECT_NE(error_of(doubling_text).find("characters after expansion"), std::string::npos);
}

}  // namespace
}  // namespace wmr
