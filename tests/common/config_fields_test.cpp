// The field visitor: ranges and their text, one validation message style, docs in declaration
// order.
#include "common/config_fields.h"

#include <gtest/gtest.h>

#include <limits>

namespace ldt {
namespace {

struct Example {
  int count = 3;
  double ratio = 0.5;
  bool on = true;
  std::string name = "x";
  std::optional<double> maybe;
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("count", &count, AtLeast(1), "how many");
    v("ratio", &ratio, OpenClosed(0, 1), "a share");
    v("on", &on, AnyValue(), "a switch");
    v("name", &name, AnyValue(), "a name");
    v("maybe", &maybe, Open(0, 1), "optional");
  }
};

std::string ErrorOf(const Example& e) {
  try {
    ValidateFields(e, "example");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(ConfigFields, LimitsContainAndDescribe) {
  EXPECT_TRUE(Closed(0, 1).Contains(0));
  EXPECT_FALSE(OpenClosed(0, 1).Contains(0));
  EXPECT_FALSE(ClosedOpen(0, 1).Contains(1));
  EXPECT_FALSE(Above(0).Contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(AnyValue().Contains(std::nan("")));
  EXPECT_EQ(Closed(0, 1).Describe(), "in [0, 1]");
  EXPECT_EQ(Open(0, 0.5).Describe(), "in (0, 0.5)");
  EXPECT_EQ(AtLeast(1).Describe(), ">= 1");
  EXPECT_EQ(Above(0).Describe(), "> 0");
  EXPECT_EQ(AnyValue().Describe(), "");
}

TEST(ConfigFields, ValidationNamesTheSectionFieldRangeAndValue) {
  Example e;
  EXPECT_EQ(ErrorOf(e), "");
  e.count = 0;
  EXPECT_EQ(ErrorOf(e), "example.count: must be >= 1, got 0");
  e.count = 1;
  e.ratio = std::nan("");
  EXPECT_EQ(ErrorOf(e), "example.ratio: must be in (0, 1], got nan");
  e.ratio = 1;
  e.maybe = 1.5;
  EXPECT_EQ(ErrorOf(e), "example.maybe: must be in (0, 1), got 1.5");
}

TEST(ConfigFields, DocsListEveryFieldInOrderWithItsValue) {
  Example e;
  e.ratio = 0.25;
  const std::vector<FieldDoc> docs = FieldDocs(e);
  ASSERT_EQ(docs.size(), 5u);
  EXPECT_EQ(docs[0].name, "count");
  EXPECT_EQ(docs[1].value, "0.25");
  EXPECT_EQ(docs[1].range, "in (0, 1]");
  EXPECT_EQ(docs[2].value, "true");
  EXPECT_EQ(docs[3].value, "\"x\"");
  EXPECT_EQ(docs[4].value, "unset");
  EXPECT_EQ(docs[4].doc, "optional");
}

}  // namespace
}  // namespace ldt
