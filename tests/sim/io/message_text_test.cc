// Tests that what a message quotes of a file can neither break its line nor drive the
// terminal, and stays bounded.
#include "sim/io/message_text.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/io/input_error.h"

namespace wmr {
namespace {

TEST(MessageText, ControlCharactersAreEscaped) {
  EXPECT_EQ(escaped_controls("a\rb\nc\x1b[2Jd\a\x7f"), "a\\x0Db\\x0Ac\\x1B[2Jd\\x07\\x7F");
  EXPECT_EQ(escaped_controls("grün, 0.5"), "grün, 0.5");  // UTF-8 stays as it is
}

TEST(MessageText, AQuotedValueIsCutAtItsBoundWithItsSize) {
  EXPECT_EQ(quoted_text(std::string(80, 'x')), std::string(80, 'x'));
  // 81 bytes: 80 kept, then the size.
  EXPECT_EQ(quoted_text(std::string(81, 'x')), std::string(80, 'x') + " ... (81 bytes)");
  // 200,000 CRs (a CSV "line" with CR-only line endings): 20 escapes of 4 bytes fit.
  const std::string crs(200000, '\r');
  std::string twenty;
  for (int i = 0; i < 20; ++i) twenty += "\\x0D";
  EXPECT_EQ(quoted_text(crs), twenty + " ... (200000 bytes)");
  // Never half a character: "ü" is 2 bytes, 79 + 2 > 80 keeps 79.
  EXPECT_EQ(quoted_text(std::string(79, 'x') + "üü"), std::string(79, 'x') + " ... (83 bytes)");
  EXPECT_LE(message_line(std::string(1 << 20, 'y')).size(), kMaxMessageBytes + 32);
}

TEST(MessageText, AnInputErrorQuotesItsValueEscapedAndBounded) {
  const InputError e(InputLocation{"s.yaml", 3, 5, "name", "bad", std::string("\x1b]0;x\a")});
  EXPECT_STREQ(e.what(), "s.yaml:3:5: name: bad (got \\x1B]0;x\\x07)");
}

}  // namespace
}  // namespace wmr
