#include "hal/number_text.h"

#include <gtest/gtest.h>

namespace flotilla::hal {
namespace {

// Tests that finite numbers parse with spaces and a leading plus.
TEST(NumberText, ParsesFiniteNumbers) {
  EXPECT_EQ(parse_finite_double(" +1.5 "), 1.5);
  EXPECT_EQ(parse_finite_double("-2e3"), -2000.0);
}

// Tests that junk, empty text, infinities and NaN are refused.
TEST(NumberText, RefusesJunkAndNonFinite) {
  for (const char* s : {"", " ", "1.5x", "abc", "inf", "nan", "1e999", "1,5"}) {
    EXPECT_FALSE(parse_finite_double(s).has_value()) << s;
  }
}

// Tests that a '+' must directly precede the number, for doubles and whole numbers alike (fuzz_config_value
// found "+    6" accepted as the integer 6 while every real key refused it).
TEST(NumberText, PlusMustPrecedeTheNumber) {
  for (const char* s : {"+    6", "+\t6", "+-5", "+", " + 1", "++1"}) {
    EXPECT_FALSE(parse_finite_double(s).has_value()) << s;
    EXPECT_FALSE(parse_whole_number(s).has_value()) << s;
  }
  EXPECT_EQ(parse_whole_number(" +6 "), 6);
  EXPECT_EQ(parse_finite_double("+.5"), 0.5);
  EXPECT_EQ(parse_whole_number("+1e3"), 1000);
}

// Tests the unsigned grammar of trial indices and seeds: plain digits over the whole uint64 range; a sign,
// a space, an exponent or one past 2^64 - 1 is refused (strtoull read "-1" as 2^64 - 1 and saturated 2^64).
TEST(NumberText, UnsignedIsPlainDigits) {
  EXPECT_EQ(parse_unsigned("0"), 0u);
  EXPECT_EQ(parse_unsigned("007"), 7u);
  EXPECT_EQ(parse_unsigned("18446744073709551615"), UINT64_MAX);
  for (const char* bad : {"", "-1", "+1", " 1", "1 ", "1e3", "1.0", "0x10", "18446744073709551616", "abc"}) {
    EXPECT_FALSE(parse_unsigned(bad).has_value()) << bad;
  }
}

// Tests that formatting is shortest and round-trips.
TEST(NumberText, FormatsShortestRoundTrip) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(-181.0), "-181");
  EXPECT_EQ(parse_finite_double(format_double(1.0 / 3.0)), 1.0 / 3.0);
}

// Tests that splitting keeps empty fields.
TEST(NumberText, SplitKeepsEmptyFields) {
  EXPECT_EQ(split_fields("1,,2", ',').size(), 3u);
  EXPECT_EQ(split_fields("", ',').size(), 1u);
}

}  // namespace
}  // namespace flotilla::hal
