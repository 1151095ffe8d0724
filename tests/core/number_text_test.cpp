#include "exoservo/core/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace exoservo::core {
namespace {

// Read back by strtod (the C library, independent of std::to_chars), every double comes back
// bit for bit, and the text is never longer than %.17g's.
TEST(NumberText, ReadsBackExactlyAndNoLongerThanPrintf) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::vector<double> values = {0.0, -0.0, 1.0, 0.1, 1e-300, std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::min()};
  for (int i = 0; i < 20000; ++i) {
    values.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  }
  for (double v : values) {
    std::string text;
    append_number(text, v);
    char printed[40];
    std::snprintf(printed, sizeof printed, "%.17g", v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    EXPECT_EQ(std::signbit(std::strtod(text.c_str(), nullptr)), std::signbit(v)) << text;
    EXPECT_LE(text.size(), std::string(printed).size()) << text << " against " << printed;
  }
}

// The human-read columns: the text of printf (the C library's, the reference) for fixed decimals
// and significant digits, over random magnitudes, the edge values, and a fixed-point number longer
// than to_chars' buffer.
TEST(NumberText, FixedAndSignificantPrintWhatPrintfPrints) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> exponent(-40, 40);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::vector<double> values = {0.0, -0.0, 0.5, 2.5, 1e-7, 2.998, 1.0 / 1500.0, 1e300, -1e300,
                                std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min()};
  for (int i = 0; i < 20000; ++i) {
    values.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  }
  for (double v : values) {
    for (int precision : {0, 4, 6, 9, 17}) {
      char printed[512];
      std::snprintf(printed, sizeof printed, "%.*f", precision, v);
      std::string text = "x";
      append_fixed(text, v, precision);
      EXPECT_EQ(text, std::string("x") + printed) << v;
      std::snprintf(printed, sizeof printed, "%.*g", precision, v);
      text = "x";
      append_significant(text, v, precision);
      EXPECT_EQ(text, std::string("x") + printed) << v;
    }
  }
}

TEST(NumberText, Appends) {
  std::string text = "x,";
  append_number(text, 0.5);
  append_number(text, -2.0);
  EXPECT_EQ(text, "x,0.5-2");
}

}  // namespace
}  // namespace exoservo::core
