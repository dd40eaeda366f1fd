// Properties on seeded random sequences: a perfect tracker scores 1; boxes shifted past IoU 0.5
// score MOTA <= 0; combining sequences sums counts.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "metrics/combine.h"
#include "tests/metrics/metrics_test_util.h"

namespace ldt::metrics {
namespace {

using testing::EvaluateText;

// people walking in separate horizontal lanes (250 px apart, boxes at most 240 px tall, so two
// people never overlap); returns gt text and the same boxes as results, shifted right by
// `shift_fraction` of the box width, with ids offset by 100
void RandomSequence(uint64_t seed, int frames, int people, double shift_fraction, std::string* gt,
                    std::string* res) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0, 1800), vel(-3, 3), size(40, 120);
  std::ostringstream g, r;
  g.precision(10);
  r.precision(10);
  for (int p = 0; p < people; ++p) {
    const double x0 = pos(rng), y0 = 250.0 * p, vx = vel(rng), vy = 0.0, w = size(rng);
    const int start = 1 + static_cast<int>(rng() % (frames / 2));
    const int end = start + static_cast<int>(rng() % (frames / 2));
    for (int f = start; f <= end; ++f) {
      const double x = x0 + vx * f, y = y0 + vy * f;
      g << f << "," << p + 1 << "," << x << "," << y << "," << w << "," << 2 * w << ",1,1,1\n";
      r << f << "," << p + 101 << "," << x + shift_fraction * w << "," << y << "," << w << ","
        << 2 * w << ",1,-1,-1,-1\n";
    }
  }
  *gt = g.str();
  *res = r.str();
}

TEST(Properties, PerfectTrackerScoresOne) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    std::string gt, res;
    RandomSequence(seed, 60, 12, 0.0, &gt, &res);
    const SequenceMetrics m = EvaluateText(gt, res, Benchmark::kMOT17);
    EXPECT_DOUBLE_EQ(m.clear.MOTA, 1.0) << seed;
    EXPECT_DOUBLE_EQ(m.clear.MOTP, 1.0) << seed;
    EXPECT_DOUBLE_EQ(m.identity.IDF1, 1.0) << seed;
    EXPECT_DOUBLE_EQ(AlphaMean(m.hota.HOTA), 1.0) << seed;
    EXPECT_DOUBLE_EQ(AlphaMean(m.hota.AssA), 1.0) << seed;
    EXPECT_EQ(m.clear.IDSW, 0) << seed;
    EXPECT_EQ(m.clear.MT, m.count.GT_IDs) << seed;
  }
}

TEST(Properties, BoxesShiftedPastHalfIoUScoreNoMota) {
  for (uint64_t seed : {4u, 5u}) {
    std::string gt, res;
    // a shift of 2/3 of the width leaves IoU (1/3)/(5/3) = 0.2
    RandomSequence(seed, 40, 8, 2.0 / 3.0, &gt, &res);
    const SequenceMetrics m = EvaluateText(gt, res, Benchmark::kMOT17);
    EXPECT_LE(m.clear.MOTA, 0.0) << seed;
    EXPECT_EQ(m.clear.CLR_TP, 0) << seed;
    EXPECT_EQ(m.identity.IDTP, 0) << seed;
  }
}

TEST(Properties, CombinationSumsCountsAndWeightsAssociationByTruePositives) {
  std::string gt1, res1, gt2, res2;
  RandomSequence(7, 50, 10, 0.05, &gt1, &res1);
  RandomSequence(8, 30, 6, 0.3, &gt2, &res2);
  SequenceMetrics a = EvaluateText(gt1, res1, Benchmark::kMOT17);
  SequenceMetrics b = EvaluateText(gt2, res2, Benchmark::kMOT17);
  const SequenceMetrics c = CombineSequences({a, b});
  EXPECT_EQ(c.clear.CLR_TP, a.clear.CLR_TP + b.clear.CLR_TP);
  EXPECT_EQ(c.clear.CLR_Frames, a.clear.CLR_Frames + b.clear.CLR_Frames);
  EXPECT_EQ(c.identity.IDTP, a.identity.IDTP + b.identity.IDTP);
  EXPECT_DOUBLE_EQ(c.clear.MOTA, (c.clear.CLR_TP - c.clear.CLR_FP - c.clear.IDSW) /
                                     (c.clear.CLR_TP + c.clear.CLR_FN));
  for (int k = 0; k < kNumAlphas; ++k) {
    const double tp = a.hota.HOTA_TP[k] + b.hota.HOTA_TP[k];
    EXPECT_DOUBLE_EQ(c.hota.HOTA_TP[k], tp);
    EXPECT_NEAR(c.hota.AssA[k],
                (a.hota.AssA[k] * a.hota.HOTA_TP[k] + b.hota.AssA[k] * b.hota.HOTA_TP[k]) /
                    std::max(1.0, tp),
                1e-15);
  }
  EXPECT_EQ(c.count.GT_IDs, a.count.GT_IDs + b.count.GT_IDs);
}

}  // namespace
}  // namespace ldt::metrics
