// Tests number formatting: shortest_text gives the shortest decimal that reads back
// as the same double (and write_shortest the same bytes), readable_text six
// significant digits as a stream prints.
#include "sim/io/number_text.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace wmr {
namespace {

double read_back(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(error, std::errc()) << text;
  EXPECT_EQ(end, text.data() + text.size()) << text;
  return value;
}

TEST(ShortestText, WritesTheShortestExactForm) {
  EXPECT_EQ(shortest_text(0.1), "0.1");  // not 0.10000000000000001
  EXPECT_EQ(shortest_text(0.0), "0");
  EXPECT_EQ(shortest_text(-0.0), "-0");  // the sign of zero is kept
  EXPECT_EQ(shortest_text(1.0), "1");
  EXPECT_EQ(shortest_text(-2.5), "-2.5");
  EXPECT_EQ(shortest_text(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest_text(1e-300), "1e-300");
  EXPECT_EQ(shortest_text(1e21), "1e+21");
  EXPECT_EQ(shortest_text(123456789.0), "123456789");
  // The longest shortest forms fit the buffer: 24 characters.
  EXPECT_EQ(shortest_text(-std::numeric_limits<double>::min()), "-2.2250738585072014e-308");
  EXPECT_EQ(shortest_text(std::numeric_limits<double>::denorm_min()), "5e-324");
  EXPECT_EQ(shortest_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(shortest_text(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(ShortestText, RoundTripsExactly) {
  // Seeded random doubles over the whole exponent range: every one reads back bit
  // for bit, and -0.0 keeps its sign.
  std::mt19937_64 random(12345);
  for (int i = 0; i < 10000; ++i) {
    std::uint64_t bits = random();
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof value);
    if (!std::isfinite(value)) continue;
    const std::string text = shortest_text(value);
    const double back = read_back(text);
    ASSERT_EQ(std::memcmp(&back, &value, sizeof value), 0) << text;
  }
  EXPECT_TRUE(std::signbit(read_back(shortest_text(-0.0))));
}

TEST(WriteShortest, WritesTheSameBytesToAStream) {
  std::ostringstream out;
  out.precision(3);  // the stream's own settings do not matter
  write_shortest(out, 0.1);
  out << ',';
  write_shortest(out, 1e-300);
  out << ',';
  write_shortest(out, 1.0 / 3.0);
  EXPECT_EQ(out.str(), "0.1,1e-300," + shortest_text(1.0 / 3.0));
  EXPECT_EQ(shortest_text(1.0 / 3.0), "0.3333333333333333");
}

TEST(ReadableText, SixSignificantDigits) {
  EXPECT_EQ(readable_text(0.001), "0.001");
  EXPECT_EQ(readable_text(1e9), "1e+09");
  EXPECT_EQ(readable_text(1.0 / 3.0), "0.333333");
  EXPECT_EQ(readable_text(123456789.0), "1.23457e+08");
  EXPECT_EQ(readable_text(-2.5), "-2.5");
  EXPECT_EQ(readable_text(0.1 + 0.2), "0.3");
  EXPECT_EQ(readable_text(0.0), "0");
}

}  // namespace
}  // namespace wmr
