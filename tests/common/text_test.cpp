#include "common/text.h"

#include <gtest/gtest.h>

TEST(Text, ParsesStrictNumbers) {
  EXPECT_EQ(ldt::ParseDouble(" 1.5 ").value(), 1.5);
  EXPECT_FALSE(ldt::ParseDouble("1.5x").has_value());
  EXPECT_FALSE(ldt::ParseDouble("").has_value());
  EXPECT_EQ(ldt::ParseInt("-7").value(), -7);
  EXPECT_FALSE(ldt::ParseInt("7.0").has_value());
}

TEST(Text, SplitsKeepingEmptyFields) {
  const auto parts = ldt::Split("a,,b", ',');
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[1], "");
}
