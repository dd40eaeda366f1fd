// Deformable attention against dense references on tiny cases.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "tracker/ldtrack/deformable_attention.h"

namespace ldt::tracker::ldtrack {
namespace {

// value [1, H*W, heads, dh] of one level
TEST(DeformableAttention, EqualWeightsOverEveryPixelCentreGiveTheMean) {
  torch::manual_seed(0);
  const int64_t h = 3, w = 4, heads = 2, dh = 5, queries = 2;
  auto value = torch::randn({1, h * w, heads, dh});
  // every pixel centre as a sampling point, equal weights
  auto centres = TokenReferencePoints({{h, w}});  // [12, 2]
  auto loc = centres.view({1, 1, 1, 1, h * w, 2}).expand({1, queries, heads, 1, h * w, 2});
  auto weights = torch::full({1, queries, heads, 1, h * w}, 1.0f / (h * w));
  auto out = DeformableAttentionCore(value, {{h, w}}, loc, weights);  // [1, q, heads * dh]
  auto dense = value.mean(1).reshape({1, 1, heads * dh}).expand({1, queries, heads * dh});
  EXPECT_TRUE(torch::allclose(out, dense, 1e-5, 1e-6));
}

TEST(DeformableAttention, SamplingAtPixelCentresEqualsGathering) {
  torch::manual_seed(1);
  const int64_t h = 4, w = 5, heads = 1, dh = 3;
  auto value = torch::randn({1, h * w, heads, dh});
  // query 0 looks at pixel (row 2, col 3), query 1 at (row 0, col 0) and (row 3, col 4) 30/70
  auto loc = torch::zeros({1, 2, 1, 1, 2, 2});
  auto centre = [&](int64_t r, int64_t c) {
    return torch::tensor({(c + 0.5f) / w, (r + 0.5f) / h});
  };
  loc[0][0][0][0][0] = centre(2, 3);
  loc[0][0][0][0][1] = centre(2, 3);
  loc[0][1][0][0][0] = centre(0, 0);
  loc[0][1][0][0][1] = centre(3, 4);
  auto weights = torch::tensor({0.5f, 0.5f, 0.3f, 0.7f}).view({1, 2, 1, 1, 2});
  auto out = DeformableAttentionCore(value, {{h, w}}, loc, weights);
  auto v = value.view({h, w, dh});
  EXPECT_TRUE(torch::allclose(out[0][0], v[2][3], 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(out[0][1], 0.3 * v[0][0] + 0.7 * v[3][4], 1e-5, 1e-6));
}

TEST(DeformableAttention, HalfwayBetweenPixelsIsTheAverageAndOutsideIsZero) {
  torch::manual_seed(2);
  const int64_t h = 2, w = 2, dh = 2;
  auto value = torch::randn({1, h * w, 1, dh});
  auto loc =
      torch::tensor({0.5f, 0.25f, 5.0f, 5.0f}).view({1, 2, 1, 1, 1, 2});  // mid top row; outside
  auto weights = torch::ones({1, 2, 1, 1, 1});
  auto out = DeformableAttentionCore(value, {{h, w}}, loc, weights);
  auto v = value.view({h, w, dh});
  EXPECT_TRUE(torch::allclose(out[0][0], 0.5 * (v[0][0] + v[0][1]), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(out[0][1], torch::zeros({dh})));
}

TEST(DeformableAttention, TwoLevelsSumTheirSamples) {
  torch::manual_seed(3);
  auto value = torch::randn({1, 4 + 1, 1, 2});  // level 0: 2x2, level 1: 1x1
  auto loc = torch::tensor({0.25f, 0.25f, 0.5f, 0.5f}).view({1, 1, 1, 2, 1, 2});
  auto weights = torch::tensor({0.4f, 0.6f}).view({1, 1, 1, 2, 1});
  auto out = DeformableAttentionCore(value, {{2, 2}, {1, 1}}, loc, weights);
  auto expected = 0.4 * value[0][0][0] + 0.6 * value[0][4][0];
  EXPECT_TRUE(torch::allclose(out[0][0], expected, 1e-5, 1e-6));
}

TEST(DeformableAttention, ModuleShapesForPointAndBoxReferences) {
  torch::manual_seed(4);
  DeformableAttention attn(16, 2, 4, 3);
  auto input = torch::randn({1, 12 + 2, 16});  // 3x4 and 1x2
  auto query = torch::randn({1, 6, 16});
  const std::vector<LevelShape> shapes{{3, 4}, {1, 2}};
  EXPECT_EQ(attn(query, torch::rand({1, 6, 2}), input, shapes).sizes(),
            (std::vector<int64_t>{1, 6, 16}));
  EXPECT_EQ(attn(query, torch::rand({1, 6, 4}), input, shapes).sizes(),
            (std::vector<int64_t>{1, 6, 16}));
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
