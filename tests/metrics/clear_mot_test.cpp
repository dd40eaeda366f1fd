// Hand-made CLEAR MOT cases: switches after gaps, keeping the previous match, MT/PT/ML boundaries.
#include "metrics/clear_mot.h"

#include <gtest/gtest.h>

#include "tests/metrics/metrics_test_util.h"

namespace ldt::metrics {
namespace {

using testing::EvaluateText;
using testing::GtRow;
using testing::ResRow;

TEST(ClearMot, IdSwitchAfterAGapIsCounted) {
  // gt 1 in frames 1..5; tracker 10 covers frames 1-2, nothing in frame 3, tracker 20 in frames 4-5
  std::string gt, res;
  for (int f = 1; f <= 5; ++f) gt += GtRow(f, 1, 100, 100);
  res += ResRow(1, 10, 100, 100) + ResRow(2, 10, 100, 100) + ResRow(4, 20, 100, 100) +
         ResRow(5, 20, 100, 100);
  const SequenceMetrics m = EvaluateText(gt, res);
  EXPECT_EQ(m.clear.IDSW, 1);
  EXPECT_EQ(m.clear.CLR_TP, 4);
  EXPECT_EQ(m.clear.CLR_FN, 1);
  // TrackEval skips a timestep without tracker dets before it forgets the previous match, so the
  // resumed track is not a fragmentation here
  EXPECT_EQ(m.clear.Frag, 0);
  EXPECT_DOUBLE_EQ(m.clear.MOTA, (4.0 - 0 - 1) / 5.0);
}

TEST(ClearMot, SwitchCountedAgainstTheLastMatchHoweverLongAgo) {
  // gt 1 visible in frames 1 and 4 only (absent between): matched to 10 then to 20 -> one switch
  const std::string gt = GtRow(1, 1, 100, 100) + GtRow(2, 2, 400, 100) + GtRow(4, 1, 100, 100);
  const std::string res = ResRow(1, 10, 100, 100) + ResRow(4, 20, 100, 100);
  EXPECT_EQ(EvaluateText(gt, res).clear.IDSW, 1);
  // the same track coming back is no switch
  const std::string same = ResRow(1, 10, 100, 100) + ResRow(4, 10, 100, 100);
  EXPECT_EQ(EvaluateText(gt, same).clear.IDSW, 0);
}

TEST(ClearMot, PreviousMatchIsKeptWhileStillValid) {
  // frame 2: tracker 10 still overlaps gt 1 with IoU 0.6 while tracker 20 fits better (IoU 1):
  // the match to 10 is kept (no switch) and 20 is a false positive
  std::string gt = GtRow(1, 1, 100, 100) + GtRow(2, 1, 100, 100);
  // a 50x100 box shifted by 12.5 px has IoU 37.5*100 / (62.5*100) = 0.6
  std::string res = ResRow(1, 10, 100, 100) + ResRow(2, 10, 112.5, 100) + ResRow(2, 20, 100, 100);
  SequenceMetrics m = EvaluateText(gt, res);
  EXPECT_EQ(m.clear.IDSW, 0);
  EXPECT_EQ(m.clear.CLR_TP, 2);
  EXPECT_EQ(m.clear.CLR_FP, 1);
  EXPECT_NEAR(m.clear.MOTP_sum, 1.6, 1e-12);
  // once the old match falls below IoU 0.5 (shift 20 px: IoU 30/70), the better track takes over
  res = ResRow(1, 10, 100, 100) + ResRow(2, 10, 120, 100) + ResRow(2, 20, 100, 100);
  m = EvaluateText(gt, res);
  EXPECT_EQ(m.clear.IDSW, 1);
  EXPECT_EQ(m.clear.CLR_TP, 2);
}

TEST(ClearMot, MatchNeedsIoUOfAtLeastOneHalf) {
  // 60 px wide boxes shifted by 20 px: IoU 40/80 = 0.5 exactly -> a match; 20.01 px -> none
  const std::string gt = GtRow(1, 1, 0, 0, 60, 100);
  EXPECT_EQ(EvaluateText(gt, ResRow(1, 1, 20, 0, 60, 100)).clear.CLR_TP, 1);
  EXPECT_EQ(EvaluateText(gt, ResRow(1, 1, 20.01, 0, 60, 100)).clear.CLR_TP, 0);
}

TEST(ClearMot, MostlyTrackedNeedsMoreThanEightyPercent) {
  // five gt ids over 5 frames, tracked in 5, 4 (= 0.8 exactly), 1 (= 0.2), 0 and 3 frames
  std::string gt, res;
  const int tracked[5] = {5, 4, 1, 0, 3};
  for (int id = 0; id < 5; ++id) {
    for (int f = 1; f <= 5; ++f) {
      gt += GtRow(f, id + 1, 100.0 * id, 0);
      if (f <= tracked[id]) res += ResRow(f, id + 1, 100.0 * id, 0);
    }
  }
  const SequenceMetrics m = EvaluateText(gt, res);
  EXPECT_EQ(m.clear.MT, 1);  // only 5/5; 4/5 = 0.8 is not > 0.8
  EXPECT_EQ(m.clear.PT, 3);  // 4/5, 3/5 and 1/5 = 0.2 (>= 0.2)
  EXPECT_EQ(m.clear.ML, 1);
  EXPECT_DOUBLE_EQ(m.clear.MTR, 0.2);
  EXPECT_DOUBLE_EQ(m.clear.PTR, 0.6);
}

TEST(ClearMot, FragmentationCountsResumedTracks) {
  // tracked, lost, tracked, lost, tracked: two fragmentations, no switch (a far false positive in
  // every frame, so that no timestep is skipped for lack of tracker dets)
  std::string gt, res;
  for (int f = 1; f <= 5; ++f) {
    gt += GtRow(f, 1, 100, 100);
    if (f % 2 == 1) res += ResRow(f, 7, 100, 100);
    res += ResRow(f, 99, 900, 900);
  }
  const SequenceMetrics m = EvaluateText(gt, res);
  EXPECT_EQ(m.clear.Frag, 2);
  EXPECT_EQ(m.clear.IDSW, 0);
}

TEST(ClearMot, EmptyResultIsAllMisses) {
  std::string gt;
  for (int f = 1; f <= 3; ++f) gt += GtRow(f, 1, 100, 100) + GtRow(f, 2, 300, 100);
  const SequenceMetrics m = EvaluateText(gt, "");
  EXPECT_EQ(m.clear.CLR_FN, 6);
  EXPECT_EQ(m.clear.CLR_TP, 0);
  EXPECT_EQ(m.clear.ML, 2);
  EXPECT_EQ(m.clear.MOTA, 0.0);
  EXPECT_EQ(m.identity.IDFN, 6);
  EXPECT_EQ(m.identity.IDF1, 0.0);
  EXPECT_EQ(AlphaMean(m.hota.HOTA), 0.0);
  EXPECT_EQ(AlphaMean(m.hota.LocA), 1.0);  // TrackEval's value for an empty tracker
  EXPECT_EQ(m.count.Dets, 0);
  EXPECT_EQ(m.count.GT_Dets, 6);
}

TEST(ClearMot, MotpStarDividesByAllGroundTruth) {
  // two gt boxes, one matched with IoU 0.6: MOTP = 0.6, MOTP* = 0.3
  const std::string gt = GtRow(1, 1, 100, 100) + GtRow(1, 2, 400, 100);
  const SequenceMetrics m = EvaluateText(gt, ResRow(1, 5, 112.5, 100));
  EXPECT_NEAR(m.clear.MOTP, 0.6, 1e-12);
  EXPECT_NEAR(MotpStar(m.clear), 0.3, 1e-12);
}

}  // namespace
}  // namespace ldt::metrics
