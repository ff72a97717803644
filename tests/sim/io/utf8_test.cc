// Tests the UTF-8 check (RFC 3629: overlong forms, surrogates, code points above
// U+10FFFF and truncated sequences are rejected at their first byte) and the
// line/column of a byte offset.
#include "sim/io/utf8.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

namespace wmr {
namespace {

TEST(FirstInvalidUtf8, AcceptsWellFormedText) {
  EXPECT_EQ(first_invalid_utf8(""), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("plain ASCII\n\t~"), std::nullopt);
  // One of each length: U+00E9 (2 bytes), U+20AC (3), U+1F600 (4).
  EXPECT_EQ(first_invalid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), std::nullopt);
  // The edges of each range: U+0080, U+07FF, U+0800, U+D7FF (last before the
  // surrogates), U+E000 (first after), U+FFFF, U+10000, U+10FFFF.
  EXPECT_EQ(first_invalid_utf8("\xC2\x80\xDF\xBF\xE0\xA0\x80\xED\x9F\xBF\xEE\x80\x80"
                               "\xEF\xBF\xBF\xF0\x90\x80\x80\xF4\x8F\xBF\xBF"),
            std::nullopt);
  // A NUL byte is a valid code point.
  EXPECT_EQ(first_invalid_utf8(std::string_view("a\0b", 3)), std::nullopt);
}

TEST(FirstInvalidUtf8, RejectsOverlongForms) {
  // '/' (U+002F) written in 2, 3 and 4 bytes; C0 and C1 can only start overlong forms.
  EXPECT_EQ(first_invalid_utf8("ab\xC0\xAF"), 2u);
  EXPECT_EQ(first_invalid_utf8("ab\xC1\xBF"), 2u);
  EXPECT_EQ(first_invalid_utf8("a\xE0\x80\xAF"), 1u);
  EXPECT_EQ(first_invalid_utf8("a\xE0\x9F\xBF"), 1u);  // U+07FF in 3 bytes
  EXPECT_EQ(first_invalid_utf8("\xF0\x80\x80\xAF"), 0u);
  EXPECT_EQ(first_invalid_utf8("\xF0\x8F\xBF\xBF"), 0u);  // U+FFFF in 4 bytes
}

TEST(FirstInvalidUtf8, RejectsSurrogates) {
  // U+D800 (first high surrogate) and U+DFFF (last low surrogate).
  EXPECT_EQ(first_invalid_utf8("x\xED\xA0\x80"), 1u);
  EXPECT_EQ(first_invalid_utf8("xy\xED\xBF\xBF"), 2u);
}

TEST(FirstInvalidUtf8, RejectsCodePointsAboveTheLastOne) {
  // U+110000 (F4 90 80 80) and lead bytes F5..FF, which could only start such.
  EXPECT_EQ(first_invalid_utf8("\xF4\x90\x80\x80"), 0u);
  EXPECT_EQ(first_invalid_utf8("ok\xF5\x80\x80\x80"), 2u);
  EXPECT_EQ(first_invalid_utf8("ok\xFF"), 2u);
}

TEST(FirstInvalidUtf8, RejectsTruncatedAndBrokenSequences) {
  EXPECT_EQ(first_invalid_utf8("end\xC3"), 3u);          // 2-byte lead at the end
  EXPECT_EQ(first_invalid_utf8("end\xE2\x82"), 3u);      // 3-byte, one missing
  EXPECT_EQ(first_invalid_utf8("end\xF0\x9F\x98"), 3u);  // 4-byte, one missing
  EXPECT_EQ(first_invalid_utf8("a\xC3"
                               "b"),
            1u);  // continuation replaced by ASCII
  EXPECT_EQ(first_invalid_utf8("a\xE2\x82"
                               "b"),
            1u);                              // third byte not a continuation
  EXPECT_EQ(first_invalid_utf8("\x80"), 0u);  // a lone continuation byte
  // The offset is that of the first bad sequence after good multi-byte text.
  EXPECT_EQ(first_invalid_utf8("\xC3\xA9\xE2\x82\xAC\x80"), 5u);
}

TEST(LineAndColumn, CountsFromOne) {
  const std::string_view text = "ab\ncd\n\nef";
  // offsets:                   01 2 34 5 6 78
  EXPECT_EQ(line_and_column_of(text, 0), (std::pair<int, int>{1, 1}));
  EXPECT_EQ(line_and_column_of(text, 1), (std::pair<int, int>{1, 2}));
  EXPECT_EQ(line_and_column_of(text, 2), (std::pair<int, int>{1, 3}));  // the '\n' itself
  EXPECT_EQ(line_and_column_of(text, 3), (std::pair<int, int>{2, 1}));
  EXPECT_EQ(line_and_column_of(text, 5), (std::pair<int, int>{2, 3}));
  EXPECT_EQ(line_and_column_of(text, 6), (std::pair<int, int>{3, 1}));  // an empty line
  EXPECT_EQ(line_and_column_of(text, 8), (std::pair<int, int>{4, 2}));
  // Past the end is clamped to the end: line 4, column 3.
  EXPECT_EQ(line_and_column_of(text, 100), (std::pair<int, int>{4, 3}));
  EXPECT_EQ(line_and_column_of("\nx", 0), (std::pair<int, int>{1, 1}));
  EXPECT_EQ(line_and_column_of("\nx", 1), (std::pair<int, int>{2, 1}));
  EXPECT_EQ(line_and_column_of("", 0), (std::pair<int, int>{1, 1}));
}

TEST(LineAndColumn, ColumnsCountBytes) {
  // Columns are byte columns: "é" is two bytes, so the 'x' after it is column 3.
  EXPECT_EQ(line_and_column("\xC3\xA9x", 2), "1:3");
  EXPECT_EQ(line_and_column("a\nbc\xFF", 4), "2:3");
}

}  // namespace
}  // namespace wmr
