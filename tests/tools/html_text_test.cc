// Tests HTML escaping of text taken from scenarios and the encoding of relative links.
#include "tools/report/html_text.h"

#include <gtest/gtest.h>

#include "tools/report/csv_fields.h"
#include "tools/report/html_page.h"

namespace wmr {
namespace {

TEST(HtmlText, EscapesMarkupAndBothQuotes) {
  EXPECT_EQ(html_escape("a<b>&\"c'd"), "a&lt;b&gt;&amp;&quot;c&#39;d");
  EXPECT_EQ(html_escape("plain_name-1.0"), "plain_name-1.0");
}

TEST(HtmlText, HrefPercentEncodesAllButUnreservedAndSlash) {
  EXPECT_EQ(html_href("run_2/report.html"), "run_2/report.html");
  EXPECT_EQ(html_href("a b#c?/<x>&\"'.png"), "a%20b%23c%3F/%3Cx%3E%26%22%27.png");
}

TEST(HtmlPage, IsSelfContainedAndEscapesTheTitle) {
  const std::string page = html_page("<script>alert(1)</script>", "<p>body</p>");
  EXPECT_NE(page.find("<meta name=\"viewport\""), std::string::npos);
  EXPECT_NE(page.find("<title>&lt;script&gt;alert(1)&lt;/script&gt;</title>"), std::string::npos);
  EXPECT_EQ(page.find("<script>"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST(CsvFields, QuotedFieldsKeepCommasAndDoubledQuotes) {
  EXPECT_EQ(csv_fields("1,\"[[0, 1], [2, 3]]\",\"say \"\"hi\"\"\",,x\r\n"),
            (std::vector<std::string>{"1", "[[0, 1], [2, 3]]", "say \"hi\"", "", "x"}));
}

}  // namespace
}  // namespace wmr
