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

TEST(Text, FirstInvalidUtf8) {
  EXPECT_EQ(ldt::FirstInvalidUtf8("plain ascii"), std::string::npos);
  EXPECT_EQ(ldt::FirstInvalidUtf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), std::string::npos);
  EXPECT_EQ(ldt::FirstInvalidUtf8("ab\xF4\xF4"), 2u);        // truncated 4-byte lead
  EXPECT_EQ(ldt::FirstInvalidUtf8("a\x80"), 1u);             // lone continuation byte
  EXPECT_EQ(ldt::FirstInvalidUtf8("\xC0\xAF"), 0u);          // overlong '/'
  EXPECT_EQ(ldt::FirstInvalidUtf8("x\xED\xA0\x80"), 1u);     // a UTF-16 surrogate
  EXPECT_EQ(ldt::FirstInvalidUtf8("\xF4\x90\x80\x80"), 0u);  // beyond U+10FFFF
  EXPECT_EQ(ldt::FirstInvalidUtf8("\xEF\xBB\xBF<robot/>"), std::string::npos);  // a BOM is UTF-8
}
