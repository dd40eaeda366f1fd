// Deformable attention against dense references on tiny cases.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "tracker/ldtrack/deformable_attention.h"
#include "tracker/ldtrack/deformable_sampling_cpu.h"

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

// The fused inference loop against the grid_sample reference, with points inside, on the edges
// and outside of three levels, two batch items and the model's head layout (8 x 16).
TEST(DeformableAttention, FusedCpuCoreEqualsTheGridSampleCore) {
  torch::manual_seed(5);
  const std::vector<LevelShape> shapes{{6, 8}, {3, 4}, {2, 2}};
  const int64_t batch = 2, tokens = 48 + 12 + 4, heads = 8, dh = 16, queries = 7, points = 4;
  auto value = torch::randn({batch, tokens, heads, dh});
  auto loc = torch::rand({batch, queries, heads, 3, points, 2}) * 1.6 - 0.3;  // [-0.3, 1.3)
  auto weights = torch::softmax(torch::randn({batch, queries, heads, 3 * points}), -1)
                     .view({batch, queries, heads, 3, points});
  auto reference = DeformableAttentionCore(value, shapes, loc, weights);
  auto fused = DeformableAttentionCoreCpu(value, shapes, loc, weights);
  ASSERT_EQ(fused.sizes(), reference.sizes());
  EXPECT_TRUE(torch::allclose(fused, reference, 1e-5, 1e-6))
      << "max difference " << (fused - reference).abs().max().item<float>();
  // a non-contiguous view of the same values gives the same result
  auto strided = value.transpose(0, 1).contiguous().transpose(0, 1);
  EXPECT_TRUE(torch::allclose(DeformableAttentionCoreCpu(strided, shapes, loc, weights), fused));
}

// The model's head width (16) takes an unrolled loop: it must give exactly the generic loop's
// floats. Each output element depends only on its own channel, so a 17-wide copy of the values
// (the generic loop) must agree bit for bit on the first 16 channels.
TEST(DeformableAttention, FusedCpuCoreUnrolledWidthEqualsTheGenericLoopExactly) {
  torch::manual_seed(8);
  const std::vector<LevelShape> shapes{{6, 8}, {3, 4}, {2, 2}};
  const int64_t tokens = 48 + 12 + 4, heads = 8, queries = 11, points = 4;
  auto value = torch::randn({1, tokens, heads, 16});
  auto wider = torch::cat({value, torch::randn({1, tokens, heads, 1})}, -1);
  auto loc = torch::rand({1, queries, heads, 3, points, 2}) * 1.6 - 0.3;
  auto weights = torch::rand({1, queries, heads, 3, points});
  auto unrolled =
      DeformableAttentionCoreCpu(value, shapes, loc, weights).view({queries, heads, 16});
  auto generic = DeformableAttentionCoreCpu(wider, shapes, loc, weights).view({queries, heads, 17});
  EXPECT_TRUE(unrolled.equal(generic.slice(-1, 0, 16)));
}

TEST(DeformableAttention, FusedCpuCoreGivesZeroForNonFiniteAndFarPoints) {
  torch::manual_seed(6);
  auto value = torch::randn({1, 4, 1, 3});  // one 2x2 level
  auto loc = torch::tensor({0.25f, 0.25f, NAN, 0.5f, 1e30f, -1e30f, INFINITY, 0.5f})
                 .view({1, 1, 1, 1, 4, 2});
  auto weights = torch::full({1, 1, 1, 1, 4}, 0.25f);
  auto out = DeformableAttentionCoreCpu(value, {{2, 2}}, loc, weights);
  EXPECT_TRUE(torch::allclose(out[0][0], 0.25 * value[0][0][0], 1e-5, 1e-6));
}

TEST(DeformableAttention, FusedCpuCoreRefusesMismatchedShapes) {
  auto value = torch::randn({1, 5, 1, 2});
  auto loc = torch::rand({1, 1, 1, 1, 1, 2});
  auto weights = torch::ones({1, 1, 1, 1, 1});
  EXPECT_ANY_THROW(DeformableAttentionCoreCpu(value, {{2, 2}}, loc, weights));  // 4 of 5 tokens
  EXPECT_ANY_THROW(DeformableAttentionCoreCpu(value, {{2, 2}, {1, 1}}, loc, weights));  // levels
  EXPECT_ANY_THROW(DeformableAttentionCoreCpu(value.to(torch::kDouble), {{2, 2}, {1, 1}},
                                              loc.to(torch::kDouble), weights));
}

// The module takes the fused loop without gradients and grid_sample with them: same output.
TEST(DeformableAttention, ModuleGivesTheSameOutputWithAndWithoutGradients) {
  torch::manual_seed(7);
  DeformableAttention attn(32, 2, 8, 4);
  {
    torch::NoGradGuard no_grad;  // non-zero offsets and weights, as after training
    for (auto& p : attn->parameters()) p.add_(torch::randn_like(p) * 0.1);
  }
  auto input = torch::randn({1, 20 + 6, 32});  // 4x5 and 2x3
  auto query = torch::randn({1, 9, 32});
  const std::vector<LevelShape> shapes{{4, 5}, {2, 3}};
  for (const auto& reference : {torch::rand({1, 9, 2}), torch::rand({1, 9, 4}) * 0.5 + 0.2}) {
    auto with_grad = attn(query, reference, input, shapes);
    ASSERT_TRUE(with_grad.requires_grad());
    torch::Tensor without;
    {
      torch::NoGradGuard no_grad;
      without = attn(query, reference, input, shapes);
    }
    EXPECT_TRUE(torch::allclose(with_grad.detach(), without, 1e-5, 1e-5))
        << "max difference " << (with_grad.detach() - without).abs().max().item<float>();
  }
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
