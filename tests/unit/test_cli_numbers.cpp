// Command-line integers: decimal only (docs/robustness.md), nothing CLI11 would guess.
#include <gtest/gtest.h>

#include <climits>

#include "app/cli/cli_numbers.hpp"

namespace eggshade {
namespace {

TEST(CliNumbers, DecimalDigitsWithAnOptionalSign) {
  EXPECT_EQ(parseDecimalInteger("64"), 64);
  EXPECT_EQ(parseDecimalInteger("064"), 64);  // leading zeros are decimal, not octal
  EXPECT_EQ(parseDecimalInteger("010"), 10);
  EXPECT_EQ(parseDecimalInteger("0"), 0);
  EXPECT_EQ(parseDecimalInteger("+64"), 64);
  EXPECT_EQ(parseDecimalInteger("-7"), -7);
  EXPECT_EQ(parseDecimalInteger("-0"), 0);
  EXPECT_EQ(parseDecimalInteger("9223372036854775807"), LLONG_MAX);
  EXPECT_EQ(parseDecimalInteger("-9223372036854775808"), LLONG_MIN);
}

TEST(CliNumbers, AnythingElseIsNotAnInteger) {
  for (const char* text : {"",
                           "+",
                           "-",
                           "0x40",
                           "0X40",
                           "0b1",
                           " 64",
                           "64 ",
                           "\t64",
                           "64\n",
                           "6 4",
                           "6_4",
                           "1e2",
                           "64.0",
                           "64.",
                           ".5",
                           "++1",
                           "+-1",
                           "--1",
                           "abc",
                           "64abc",
                           "\xd9\xa4",
                           "9223372036854775808",
                           "-9223372036854775809",
                           "99999999999999999999999"})
    EXPECT_FALSE(parseDecimalInteger(text)) << '"' << text << '"';
  EXPECT_FALSE(
      parseDecimalInteger(std::string_view("6\0"
                                           "4",
                                           3)));
}

}  // namespace
}  // namespace eggshade
