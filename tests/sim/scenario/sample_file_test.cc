// Tests the CSV reader of samples on a layout of its own: what it accepts (comments,
// blank lines, CRLF, spaces, optional columns) and what it refuses, message by message.
#include "sim/scenario/sample_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/io/input_error.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;

const SampleFileLayout kLayout{{"s", "v"}, {"a", "b"}, 2};

class SampleFile : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::path(::testing::TempDir()) /
            ("sample_file_" + std::to_string(getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv");
  }
  void TearDown() override { fs::remove(file_); }

  std::shared_ptr<const SampleTable> read(const std::string& text) const {
    std::ofstream(file_, std::ios::binary) << text;
    return read_sample_file(file_, kLayout);
  }
  std::string error_of(const std::string& text) const {
    try {
      read(text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string at(int line) const { return file_.string() + ":" + std::to_string(line) + ": "; }

  fs::path file_;
};

TEST_F(SampleFile, ReadsColumnsAndTheLineOfEachRow) {
  const auto table = read("# header next\r\ns,v,a\r\n\r\n0, 1.5 ,+2\r\n  # a pause\n1,-2,3e-1\n");
  EXPECT_EQ(table->source, file_.string());
  EXPECT_EQ(table->columns, (std::vector<std::string>{"s", "v", "a"}));
  EXPECT_EQ(table->rows(), 2u);
  EXPECT_EQ(table->lines, (std::vector<int>{4, 6}));
  EXPECT_EQ(table->values[1], (std::vector<double>{1.5, -2.0}));
  EXPECT_EQ(table->values[2], (std::vector<double>{2.0, 0.3}));
  EXPECT_EQ(table->column_index("a"), 2u);
  EXPECT_FALSE(table->column_index("b"));
}

TEST_F(SampleFile, AcceptsTheDeclaredHeadersOnly) {
  EXPECT_EQ(accepted_headers(kLayout), "s,v or s,v,a or s,v,a,b");
  EXPECT_EQ(error_of("s,v,b\n0,0,0\n1,1,1\n"),
            at(1) + "expected the header s,v or s,v,a or s,v,a,b (got s,v,b)");
  EXPECT_EQ(error_of("v,s\n"), at(1) + "expected the header s,v or s,v,a or s,v,a,b (got v,s)");
  EXPECT_EQ(error_of("# nothing\n\n"),
            at(1) +
                "expected the header s,v or s,v,a or s,v,a,b (got only comments and blank "
                "lines)");
}

TEST_F(SampleFile, RefusesValuesThatAreNotFiniteNumbers) {
  EXPECT_EQ(error_of("s,v\n0,0\n1,1x\n"), at(3) + "column v: expected a number (got 1x)");
  EXPECT_EQ(error_of("s,v\n0,0\n1,inf\n"), at(3) + "column v: must be finite (got inf)");
  EXPECT_EQ(error_of("s,v\n0,0\n1,1,2\n"), at(3) +
                                               "expected 2 values (s, v) as in the header "
                                               "(got 3)");
}

// CR-only line endings make the whole file one line: the message quotes 80 bytes of it,
// escaped, not 4.8 MB of raw CRs; an ESC in a value reaches no terminal.
TEST_F(SampleFile, AMessageQuotesAtMostEightyBytesEscaped) {
  std::string crs = "s,v";
  for (int i = 0; i < 200000; ++i) crs += "\r" + std::to_string(i) + ",0";
  const std::string message = error_of(crs);
  EXPECT_EQ(
      message.rfind(at(1) + "expected the header s,v or s,v,a or s,v,a,b (got s,v\\x0D0,0", 0), 0u)
      << message.substr(0, 200);
  EXPECT_NE(message.find(" bytes))"), std::string::npos) << message.substr(0, 200);
  EXPECT_LT(message.size(), at(1).size() + 160);
  EXPECT_EQ(message.find('\r'), std::string::npos);
  EXPECT_EQ(error_of("s,v\n0,0\n1,\x1b[31m\n"),
            at(3) + "column v: expected a number (got \\x1B[31m)");
}

TEST_F(SampleFile, NeedsEnoughRowsAndAnIncreasingFirstColumn) {
  EXPECT_EQ(error_of("# one row\ns,v\n0,0\n"),
            at(2) + "expected at least 2 rows of samples after the header (got 1)");
  EXPECT_EQ(error_of("s,v\n0,0\n1,0\n-1,0\n"),
            at(4) + "s must increase strictly from row to row, after 1 on line 3 (got -1)");
}

TEST_F(SampleFile, MissingFile) {
  try {
    read_sample_file(file_, kLayout);
    FAIL() << "read a file that is not there";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file_.string() + ": no such file");
  }
}

}  // namespace
}  // namespace wmr
