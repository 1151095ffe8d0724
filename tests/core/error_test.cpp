#include "exoservo/core/error.hpp"

#include <gtest/gtest.h>

namespace exoservo {
namespace {

TEST(ConfigError, MessageNamesFileLineKeyAndValue) {
  const ConfigError e("robots/x.yaml", 12, "joints[2].dh.d_m", "abc", "expected a number");
  EXPECT_STREQ(e.what(), "robots/x.yaml:12: joints[2].dh.d_m: expected a number (value: abc)");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "joints[2].dh.d_m");
  EXPECT_EQ(e.value(), "abc");
}

TEST(ConfigError, OmitsUnknownParts) {
  const ConfigError e("f.yaml", 0, "", "", "cannot open the file for reading");
  EXPECT_STREQ(e.what(), "f.yaml: cannot open the file for reading");
}

TEST(Error, EveryKindDerivesFromTheRoot) {
  EXPECT_THROW(throw ConfigError("f", 1, "k", "v", "p"), Error);
  EXPECT_THROW(throw InputError("x"), Error);
  EXPECT_THROW(throw DatasetError("x"), Error);
  EXPECT_THROW(throw CalibrationError("x"), Error);
  EXPECT_THROW(throw DriverError("x"), Error);
}

}  // namespace
}  // namespace exoservo
