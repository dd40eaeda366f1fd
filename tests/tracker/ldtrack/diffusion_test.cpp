// The LBD noise schedule, forward diffusion, DDIM step and GT padding.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "tracker/ldtrack/diffusion.h"

namespace ldt::tracker::ldtrack {
namespace {

double F(double t) {
  const double v = std::cos((t / 1000.0 + 0.008) / 1.008 * M_PI / 2.0);
  return v * v;
}

TEST(CosineSchedule, AlphaBarMatchesTheFormula) {
  CosineSchedule s(1000);
  ASSERT_EQ(s.Steps(), 1000);
  // without clipping the product telescopes to f(s + 1) / f(0)
  EXPECT_NEAR(s.AlphaBar(0), F(1) / F(0), 1e-12);
  EXPECT_NEAR(s.AlphaBar(500), F(501) / F(0), 1e-9);
  // the last beta is clipped to 0.999
  EXPECT_NEAR(s.AlphaBar(999), F(999) / F(0) * (1.0 - 0.999), 1e-12);
  EXPECT_NEAR(s.AlphaBar(0), 0.99996, 1e-5);
  EXPECT_NEAR(s.AlphaBar(500), 0.4923, 1e-3);
  for (int i = 1; i < 1000; ++i) EXPECT_LT(s.AlphaBar(i), s.AlphaBar(i - 1));
}

TEST(CosineSchedule, DdimStepRecoversTheForwardProcess) {
  CosineSchedule s(1000);
  torch::manual_seed(0);
  auto x0 = torch::randn({5, 4}, torch::kDouble);
  auto eps = torch::randn({5, 4}, torch::kDouble);
  auto x700 = s.QSample(x0, 700, eps);
  EXPECT_TRUE(torch::allclose(
      x700, std::sqrt(s.AlphaBar(700)) * x0 + std::sqrt(1 - s.AlphaBar(700)) * eps));
  // with the true x0 the deterministic step lands exactly on q(x_300 | x0) with the same noise
  EXPECT_TRUE(torch::allclose(s.DdimStep(x700, 700, 300, x0), s.QSample(x0, 300, eps), 1e-9, 1e-9));
  EXPECT_TRUE(torch::equal(s.DdimStep(x700, 700, -1, x0), x0));
}

TEST(CosineSchedule, SamplingPairsFollowDiffusionDet) {
  CosineSchedule s(1000);
  const auto one = s.SamplingPairs(1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], std::make_pair(999, -1));
  const auto four = s.SamplingPairs(4);
  const std::vector<std::pair<int, int>> expected{{999, 749}, {749, 499}, {499, 249}, {249, -1}};
  EXPECT_EQ(four, expected);
}

TEST(BoxSignal, RoundTripsAndClamps) {
  auto boxes = torch::tensor({0.1f, 0.5f, 0.9f, 0.25f}).view({1, 4});
  EXPECT_TRUE(torch::allclose(SignalToBoxes(BoxesToSignal(boxes, 2.0), 2.0), boxes));
  EXPECT_TRUE(torch::allclose(BoxesToSignal(boxes, 2.0),
                              torch::tensor({-1.6f, 0.0f, 1.6f, -1.0f}).view({1, 4})));
  auto far = torch::tensor({-10.0f, 10.0f, 0.0f, 1.0f}).view({1, 4});
  EXPECT_TRUE(torch::allclose(SignalToBoxes(far, 2.0),
                              torch::tensor({0.0f, 1.0f, 0.5f, 0.75f}).view({1, 4})));
}

TEST(PadBoxes, KeepsGroundTruthAndPadsFromTheNormal) {
  std::mt19937_64 rng(3);
  auto gt = torch::tensor({0.2f, 0.3f, 0.1f, 0.4f, 0.6f, 0.6f, 0.2f, 0.5f}).view({2, 4});
  auto padded = PadBoxes(gt, 4000, rng);
  ASSERT_EQ(padded.sizes(), (std::vector<int64_t>{4000, 4}));
  EXPECT_TRUE(torch::equal(padded.narrow(0, 0, 2), gt));
  auto pad = padded.narrow(0, 2, 3998);
  EXPECT_NEAR(pad.mean().item<double>(), 0.5, 0.01);
  EXPECT_NEAR(pad.narrow(1, 0, 1).std().item<double>(), 1.0 / 6.0, 0.01);
  EXPECT_GE(pad.min().item<double>(), 0.0);
  EXPECT_LE(pad.max().item<double>(), 1.0);
  std::mt19937_64 rng2(3);
  EXPECT_EQ(PadBoxes(gt, 1, rng2).size(0), 1);
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
