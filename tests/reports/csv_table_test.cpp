// Reading CSV result files: quoting, numbers, errors naming the file and line.

#include "reports/html/csv_table.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/config/input_error.hpp"

namespace dctsync::reports::html {
namespace {

TEST(ParseCsv, HeaderRowsQuotesAndNumbers) {
  const CsvTable t = ParseCsv("case,name,x\r\n0,\"a, \"\"b\"\"\",1.5\n1,c,\n", "f.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"case", "name", "x"}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "a, \"b\"");
  EXPECT_EQ(t.Column("x"), 2u);
  EXPECT_FALSE(t.Column("y"));
  EXPECT_TRUE(t.IsNumeric(2));
  EXPECT_FALSE(t.IsNumeric(1));
  const auto x = t.Numbers(2);
  EXPECT_DOUBLE_EQ(x[0], 1.5);
  EXPECT_TRUE(std::isnan(x[1]));
  EXPECT_FALSE(ParseNumber("1.5abc"));
}

TEST(ParseCsv, ErrorsNameTheFileAndLine) {
  try {
    ParseCsv("a,b\n1,2\n3\n", "dir/results.csv");
    FAIL();
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dir/results.csv: line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseCsv("", "f.csv"), config::InputError);
  EXPECT_THROW(ParseCsv("a,\"b\n", "f.csv"), config::InputError);
}

}  // namespace
}  // namespace dctsync::reports::html
