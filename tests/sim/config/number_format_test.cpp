// Numbers in files: ShortestNumber round-trips every double bitwise and no shorter decimal does;
// JsonText keeps nlohmann's layout and writes its doubles the same way.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "sim/config/format.hpp"
#include "sim/config/json_text.hpp"

namespace dctsync::config {
namespace {

double Parse(const std::string& text) {
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(result.ec, std::errc()) << text;
  EXPECT_EQ(result.ptr, text.data() + text.size()) << text;
  return value;
}

// The significant digits of a decimal text ("-1.250e-07" -> "125").
std::string Digits(const std::string& text) {
  std::string digits;
  for (char c : text.substr(0, text.find('e')))
    if (c >= '0' && c <= '9') digits += c;
  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
  while (!digits.empty() && digits.back() == '0') digits.pop_back();
  return digits;
}

// No decimal with one significant digit fewer than `text` parses back to `value`: the candidates
// are the two such decimals either side of it, found from the correctly rounded one and its neighbours.
bool NoShorterRoundTrips(double value, const std::string& text) {
  const int digits = static_cast<int>(Digits(text).size());
  if (digits <= 1) return true;
  const int decimals = digits - 2;
  char rounded[64];
  std::snprintf(rounded, sizeof rounded, "%.*e", decimals, std::abs(value));  // "d.ddde+XX"
  std::string mantissa(rounded, std::strchr(rounded, 'e'));
  mantissa.erase(std::remove(mantissa.begin(), mantissa.end(), '.'), mantissa.end());
  const long long m = std::stoll(mantissa);
  const int exponent = std::atoi(std::strchr(rounded, 'e') + 1) - decimals;
  for (long long candidate : {m - 1, m, m + 1}) {
    const std::string shorter = (value < 0 ? "-" : "") + std::to_string(candidate) + "e" + std::to_string(exponent);
    if (std::bit_cast<std::uint64_t>(std::strtod(shorter.c_str(), nullptr)) == std::bit_cast<std::uint64_t>(value))
      return false;
  }
  return true;
}

// The significant digits as few as they can be (checked on the scientific form, since a large
// integral value is written in full: 2^70 as "1180591620717411303424"), and no longer text than that.
void ExpectShortestRoundTrip(double value) {
  const std::string text = ShortestNumber(value);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(Parse(text)), std::bit_cast<std::uint64_t>(value)) << text;
  char scientific[64];
  const auto end = std::to_chars(scientific, scientific + sizeof scientific, value, std::chars_format::scientific).ptr;
  const std::string digits(scientific, end);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(Parse(digits)), std::bit_cast<std::uint64_t>(value)) << digits;
  EXPECT_TRUE(NoShorterRoundTrips(value, digits)) << digits << " has a digit too many";
  EXPECT_LE(text.size(), digits.size()) << text;
}

TEST(ShortestNumber, WritesTheDecimalAPersonTyped) {
  EXPECT_EQ(ShortestNumber(0.6), "0.6");
  EXPECT_EQ(ShortestNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(ShortestNumber(0.003125), "0.003125");
  EXPECT_EQ(ShortestNumber(-0.4), "-0.4");
  EXPECT_EQ(ShortestNumber(1e-5), "1e-05");
  EXPECT_EQ(ShortestNumber(3.0), "3");
  EXPECT_EQ(ShortestNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(ShortestNumber(std::nan("")), "nan");
}

TEST(ShortestNumber, RoundTripsEdgeCasesBitwise) {
  using L = std::numeric_limits<double>;
  for (double v : {0.0, -0.0, L::min(), -L::min(), L::max(), L::lowest(), L::denorm_min(), L::epsilon(), 1.0,
                   std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0), 0.1, 1.0 / 3.0, 2.0 / 3.0, 1e21, 1e22, 1e23,
                   9007199254740993.0, 5e-324, 2.2250738585072009e-308, 1.7976931348623157e308, 123456789012345680.0,
                   1180591620717411303424.0})
    ExpectShortestRoundTrip(v);
}

TEST(ShortestNumber, RoundTripsRandomDoublesBitwiseAndShortest) {
  std::mt19937_64 random(20260101);
  std::uniform_real_distribution<double> everyday(-1e4, 1e4);
  for (int i = 0; i < 100000; ++i) {
    const double any_bits = std::bit_cast<double>(random());
    if (std::isfinite(any_bits)) ExpectShortestRoundTrip(any_bits);
    ExpectShortestRoundTrip(everyday(random));
    ExpectShortestRoundTrip(std::round(everyday(random) * 1000.0) / 1000.0);  // a typed value: 1.234
  }
}

TEST(FormatNumber, RoundsToTheSignificantDigitsAsked) {
  EXPECT_EQ(FormatNumber(1181.915813, 4), "1182");
  EXPECT_EQ(FormatNumber(0.0123456, 4), "0.01235");
  EXPECT_EQ(FormatNumber(48.04, 3), "48");
  EXPECT_EQ(FormatNumber(-0.4), "-0.4");
  EXPECT_EQ(FormatNumber(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(FormatNumber(0.0005), "0.0005");
  EXPECT_EQ(FormatNumber(1200.0, 2), "1.2e+03");
  EXPECT_EQ(FormatNumber(1200.0), "1200");
  EXPECT_EQ(FormatNumber(0.6, 17), "0.6");
}

// Up to 15 digits (where every decimal of that many digits survives a double) the message form
// is printf's "%.<digits>g", the C library's rounding and layout, over random values of every magnitude.
TEST(FormatNumber, IsPrintfsGeneralFormUpTo15Digits) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 20), digits(1, 15);
  for (int i = 0; i < 20000; ++i) {
    const double v = mantissa(random) * std::pow(10.0, exponent(random));
    const int d = digits(random);
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.*g", d, v);
    EXPECT_EQ(FormatNumber(v, d), expected) << d;
  }
}

TEST(JsonText, KeepsTheTwoSpaceLayoutAndWritesShortestDoubles) {
  const Json document = {{"a", 0.6}, {"b", Json::array({1, 2.5, nullptr})}, {"c", Json::object()},
                         {"d", Json::array()}, {"e", "x\"y\n"}, {"f", true}, {"g", 2.0}};
  EXPECT_EQ(JsonText(document),
            "{\n  \"a\": 0.6,\n  \"b\": [\n    1,\n    2.5,\n    null\n  ],\n  \"c\": {},\n  \"d\": [],\n"
            "  \"e\": \"x\\\"y\\n\",\n  \"f\": true,\n  \"g\": 2.0\n}\n");
  EXPECT_EQ(JsonText(Json(std::numeric_limits<double>::quiet_NaN())), "null\n");
}

TEST(JsonText, ParsesBackToTheSameDocumentBitwise) {
  std::mt19937_64 random(7);
  Json values = Json::array();
  for (int i = 0; i < 5000; ++i) {
    const double v = std::bit_cast<double>(random());
    if (std::isfinite(v)) values.push_back(v);
  }
  const Json parsed = Json::parse(JsonText(values));
  ASSERT_EQ(parsed.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(parsed[i].get<double>()), std::bit_cast<std::uint64_t>(values[i].get<double>()));
  EXPECT_EQ(JsonText(Json::parse(JsonText(values))), JsonText(values));
}

}  // namespace
}  // namespace dctsync::config
