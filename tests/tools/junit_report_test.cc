// Tests tools/junit_report: the XML parses back (tinyxml2) with the right counts,
// attributes, failure and error elements, and escapes what XML cannot carry raw.
#include "tools/cli/junit_report.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <string>

namespace wmr {
namespace {

using Outcome = JunitTestCase::Outcome;

JunitReport three_cases() {
  JunitReport report;
  report.test_cases.push_back({"circle",
                               "wmrsim.kinematic",
                               "scenarios/circle.yaml",
                               0.25,
                               Outcome::kPassed,
                               "",
                               "",
                               "",
                               {{"rms_position_error_m", "now 0.1, baseline 0.08, +25 %, worse"}},
                               "against the baseline b/circle:\nrms_position_error_m ...\n"});
  report.test_cases.push_back({"line <fast> & \"hot\"",
                               "wmrsim.physics",
                               "line.yaml",
                               0.5,
                               Outcome::kFailure,
                               "threshold_missed",
                               "rms_position_error_m = 0.2 > max 0.1",
                               "rms_position_error_m: value 0.2, limit <= 0.1: FAIL\n",
                               {},
                               ""});
  report.test_cases.push_back({"bad",
                               "wmrsim",
                               "bad.yaml",
                               0.0,
                               Outcome::kError,
                               "bad_input",
                               "bad.yaml:3:7: physics.dt: must be > 0 (got -1)\x01",
                               "",
                               {},
                               ""});
  return report;
}

TEST(JunitReport, ParsesBackWithCountsAndOneTestCaseEach) {
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(junit_xml(three_cases()).c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const tinyxml2::XMLElement* suites = doc.FirstChildElement("testsuites");
  ASSERT_NE(suites, nullptr);
  EXPECT_EQ(suites->IntAttribute("tests"), 3);
  EXPECT_EQ(suites->IntAttribute("failures"), 1);
  EXPECT_EQ(suites->IntAttribute("errors"), 1);
  EXPECT_DOUBLE_EQ(suites->DoubleAttribute("time"), 0.75);
  const tinyxml2::XMLElement* suite = suites->FirstChildElement("testsuite");
  ASSERT_NE(suite, nullptr);
  EXPECT_EQ(suite->IntAttribute("tests"), 3);
  int cases = 0;
  for (auto* c = suite->FirstChildElement("testcase"); c; c = c->NextSiblingElement("testcase")) {
    ++cases;
  }
  EXPECT_EQ(cases, 3);
}

TEST(JunitReport, FailureAndErrorCarryMessageTypeAndEscapedText) {
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(junit_xml(three_cases()).c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* pass =
      doc.FirstChildElement("testsuites")->FirstChildElement("testsuite")->FirstChildElement();
  EXPECT_STREQ(pass->Attribute("name"), "circle");
  EXPECT_STREQ(pass->Attribute("classname"), "wmrsim.kinematic");
  EXPECT_DOUBLE_EQ(pass->DoubleAttribute("time"), 0.25);
  // A passed case has no failure; its baseline comparison is properties and system-out.
  EXPECT_EQ(pass->FirstChildElement("failure"), nullptr);
  const tinyxml2::XMLElement* property =
      pass->FirstChildElement("properties")->FirstChildElement("property");
  EXPECT_STREQ(property->Attribute("name"), "rms_position_error_m");
  EXPECT_STREQ(property->Attribute("value"), "now 0.1, baseline 0.08, +25 %, worse");
  EXPECT_EQ(property->NextSiblingElement(), nullptr);
  EXPECT_STREQ(pass->FirstChildElement("system-out")->GetText(),
               "against the baseline b/circle:\nrms_position_error_m ...\n");

  const tinyxml2::XMLElement* fail = pass->NextSiblingElement("testcase");
  EXPECT_STREQ(fail->Attribute("name"), "line <fast> & \"hot\"");
  const tinyxml2::XMLElement* failure = fail->FirstChildElement("failure");
  ASSERT_NE(failure, nullptr);
  EXPECT_STREQ(failure->Attribute("type"), "threshold_missed");
  EXPECT_STREQ(failure->Attribute("message"), "rms_position_error_m = 0.2 > max 0.1");
  EXPECT_STREQ(failure->GetText(), "rms_position_error_m: value 0.2, limit <= 0.1: FAIL\n");
  EXPECT_EQ(fail->FirstChildElement("properties"), nullptr);  // none given: no element
  EXPECT_EQ(fail->FirstChildElement("system-out"), nullptr);

  const tinyxml2::XMLElement* error = fail->NextSiblingElement("testcase")->FirstChildElement();
  ASSERT_NE(error, nullptr);
  EXPECT_STREQ(error->Name(), "error");
  EXPECT_STREQ(error->Attribute("type"), "bad_input");
  // The control character cannot appear in XML 1.0: it is replaced.
  EXPECT_STREQ(error->Attribute("message"), "bad.yaml:3:7: physics.dt: must be > 0 (got -1)?");
}

TEST(JunitReport, EmptyReportIsValid) {
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(junit_xml(JunitReport{}).c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_EQ(doc.FirstChildElement("testsuites")->IntAttribute("tests"), 0);
}

}  // namespace
}  // namespace wmr
