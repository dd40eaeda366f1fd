// Pair distances and the pair AUC of `train-reid --check`.
#include "tracker/reid/embedding_separation.h"

#include <gtest/gtest.h>

namespace ldt::tracker {
namespace {

TEST(EmbeddingSeparation, AucCountsWinsAndHalvesTies) {
  // pairs (same, different): 0.1<0.15 win, 0.1<0.3 win, 0.2>0.15 loss, 0.2<0.3 win -> 3 / 4
  SeparationStats s = Separation({0.1, 0.2}, {0.15, 0.3});
  EXPECT_DOUBLE_EQ(s.auc, 0.75);
  EXPECT_DOUBLE_EQ(s.same, 0.15);
  EXPECT_DOUBLE_EQ(s.different, 0.225);
  EXPECT_EQ(s.same_pairs, 2);
  EXPECT_DOUBLE_EQ(Separation({0.2}, {0.2}).auc, 0.5);
  EXPECT_DOUBLE_EQ(Separation({}, {0.2}).auc, 0.0);
}

TEST(EmbeddingSeparation, PairDistancesSplitByIdentity) {
  const std::vector<std::vector<float>> e{{1, 0}, {1, 0}, {0, 1}};
  std::vector<double> same, diff;
  AddPairDistances(e, {7, 7, 8}, &same, &diff);
  EXPECT_EQ(same, (std::vector<double>{0.0}));
  EXPECT_EQ(diff, (std::vector<double>{1.0, 1.0}));
}

}  // namespace
}  // namespace ldt::tracker
