#include "tracker/ldtrack/hard_negatives.h"

#include <gtest/gtest.h>

#include "tracker/ldtrack/box_ops.h"

namespace ldt::tracker::ldtrack {
namespace {

// normalised cxcywh rows -> [n, 4] tensor
torch::Tensor Boxes(std::vector<float> v) {
  return torch::tensor(v).view({-1, 4});
}

TEST(HardNegativeBoxes, AreUnionsOfPeopleStandingCloseThenFragments) {
  // two people side by side with a gap of a tenth of their width; a third far away
  const auto gt = Boxes({0.30f, 0.5f, 0.2f, 0.6f, 0.52f, 0.5f, 0.2f, 0.6f, 0.9f, 0.2f, 0.1f, 0.2f});
  std::mt19937_64 rng(7);
  const auto neg = HardNegativeBoxes(gt, 5, 0.5, rng);
  ASSERT_EQ(neg.size(0), 5);
  // the only close pair gives the only union: x 0.2-0.62, y 0.2-0.8 (IoU 0.476 with each)
  EXPECT_TRUE(torch::allclose(neg[0], torch::tensor({0.41f, 0.5f, 0.42f, 0.6f}), 1e-5, 1e-6));
  const auto iou = PairwiseIou(CxcywhToXyxy(neg), CxcywhToXyxy(gt));
  EXPECT_LT(iou.max().item<double>(), 0.5);
  // fragments lie inside one person's box and cover 25-45% of it
  for (int64_t k = 1; k < neg.size(0); ++k) {
    const auto inside = PairwiseIou(CxcywhToXyxy(neg[k].view({1, 4})), CxcywhToXyxy(gt));
    const double best = inside.max().item<double>();
    EXPECT_GE(best, 0.25 - 1e-5) << k;
    EXPECT_LE(best, 0.45 + 1e-5) << k;
  }
  EXPECT_GE(neg.min().item<double>(), 0.0);
}

TEST(HardNegativeBoxes, SkipUnionsThatAreNearlyOnePerson) {
  // a small person in front of a large one: their union is the large box (IoU 1 with it)
  const auto gt = Boxes({0.5f, 0.5f, 0.4f, 0.8f, 0.5f, 0.6f, 0.1f, 0.2f});
  std::mt19937_64 rng(1);
  const auto neg = HardNegativeBoxes(gt, 1, 0.5, rng);
  ASSERT_EQ(neg.size(0), 1);  // a fragment instead
  EXPECT_LT(PairwiseIou(CxcywhToXyxy(neg), CxcywhToXyxy(gt)).max().item<double>(), 0.5);
}

TEST(HardNegativeBoxes, DrawNothingWhenOffOrWithoutPeople) {
  std::mt19937_64 rng(5), untouched(5);
  EXPECT_EQ(HardNegativeBoxes(Boxes({0.5f, 0.5f, 0.2f, 0.4f}), 0, 0.5, rng).size(0), 0);
  EXPECT_EQ(HardNegativeBoxes(torch::zeros({0, 4}), 4, 0.5, rng).size(0), 0);
  EXPECT_EQ(rng(), untouched());  // no draws: runs without the option keep their RNG stream
}

TEST(HardNegativeBoxes, SkipPeopleFarApart) {
  // two people three widths apart: no union, fragments only (each inside one person's box)
  const auto gt = Boxes({0.2f, 0.5f, 0.1f, 0.4f, 0.6f, 0.5f, 0.1f, 0.4f});
  std::mt19937_64 rng(2);
  const auto neg = HardNegativeBoxes(gt, 4, 0.5, rng);
  ASSERT_EQ(neg.size(0), 4);
  EXPECT_LE(neg.select(1, 2).max().item<double>(), 0.1 + 1e-6);  // no box wider than a person
}

TEST(HardNegativeBoxes, SameSeedSameBoxes) {
  const auto gt = Boxes({0.3f, 0.5f, 0.2f, 0.6f, 0.4f, 0.5f, 0.2f, 0.6f, 0.5f, 0.5f, 0.2f, 0.6f});
  std::mt19937_64 a(11), b(11);
  EXPECT_TRUE(torch::equal(HardNegativeBoxes(gt, 8, 0.5, a), HardNegativeBoxes(gt, 8, 0.5, b)));
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
