// MOT17 distractor preprocessing and the MOT15 rules, ported from TrackEval's MotChallenge2DBox.
#include "metrics/preprocessing.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "tests/metrics/metrics_test_util.h"

namespace ldt::metrics {
namespace {

using testing::EvaluateText;
using testing::GtRow;
using testing::ResRow;

// gt: pedestrian 1, distractor (class 8, conf 0) 2, static person (class 7) 3, ignored pedestrian
// (class 1, conf 0) 4; the tracker has a box on each of them
const std::string kGt = GtRow(1, 1, 0, 0) + GtRow(1, 2, 200, 0, 50, 100, 0, 8) +
                        GtRow(1, 3, 400, 0, 50, 100, 1, 7) + GtRow(1, 4, 600, 0, 50, 100, 0, 1);
const std::string kRes =
    ResRow(1, 11, 0, 0) + ResRow(1, 12, 200, 0) + ResRow(1, 13, 400, 0) + ResRow(1, 14, 600, 0);

TEST(Preprocessing, Mot17RemovesTrackerBoxesOnDistractors) {
  SequenceData data;
  const SequenceMetrics m = EvaluateText(kGt, kRes, Benchmark::kMOT17, 0, nullptr, &data);
  // boxes on classes 8 and 7 are removed; the box on the conf-0 pedestrian stays and is a false
  // positive
  EXPECT_EQ(m.count.Dets, 2);
  EXPECT_EQ(m.count.GT_Dets, 1);
  EXPECT_EQ(m.clear.CLR_TP, 1);
  EXPECT_EQ(m.clear.CLR_FP, 1);
  EXPECT_EQ(m.clear.CLR_FN, 0);
  ASSERT_EQ(data.tracker_original_ids.size(), 2u);
  EXPECT_EQ(data.tracker_original_ids[0], 11);
  EXPECT_EQ(data.tracker_original_ids[1], 14);
}

TEST(Preprocessing, DistractorNeedsAMatchOfIoUOneHalf) {
  // a box that only grazes the distractor (IoU < 0.5) is kept and counts as a false positive
  const SequenceMetrics m = EvaluateText(kGt, ResRow(1, 12, 230, 0), Benchmark::kMOT17);
  EXPECT_EQ(m.count.Dets, 1);
  EXPECT_EQ(m.clear.CLR_FP, 1);
}

TEST(Preprocessing, Mot20AlsoRemovesNonMotVehicles) {
  const std::string gt = GtRow(1, 1, 0, 0) + GtRow(1, 2, 200, 0, 50, 100, 1, 6);
  const std::string res = ResRow(1, 11, 0, 0) + ResRow(1, 12, 200, 0);
  EXPECT_EQ(EvaluateText(gt, res, Benchmark::kMOT17).clear.CLR_FP, 1);
  EXPECT_EQ(EvaluateText(gt, res, Benchmark::kMOT20).clear.CLR_FP, 0);
}

TEST(Preprocessing, Mot15KeepsAllTrackerBoxesAndDropsOnlyConfZeroGt) {
  const SequenceMetrics m = EvaluateText(kGt, kRes, Benchmark::kMOT15);
  // gt kept: ids 1 and 3 (conf != 0, any class); no tracker box removed
  EXPECT_EQ(m.count.GT_Dets, 2);
  EXPECT_EQ(m.count.Dets, 4);
  EXPECT_EQ(m.clear.CLR_TP, 2);
  EXPECT_EQ(m.clear.CLR_FP, 2);
}

TEST(Preprocessing, IdsAreRelabelledContiguouslyInIdOrder) {
  const std::string gt = GtRow(1, 50, 0, 0) + GtRow(1, 7, 200, 0) + GtRow(2, 1000, 0, 0);
  SequenceData data;
  EvaluateText(gt, ResRow(2, 3, 0, 0), Benchmark::kMOT17, 0, nullptr, &data);
  EXPECT_EQ(data.num_gt_ids, 3);
  ASSERT_EQ(data.gt_ids[0].size(), 2u);
  EXPECT_EQ(data.gt_ids[0][0], 1);  // id 50 -> 1, file order kept
  EXPECT_EQ(data.gt_ids[0][1], 0);  // id 7 -> 0
  EXPECT_EQ(data.gt_ids[1][0], 2);  // id 1000 -> 2
}

TEST(Preprocessing, RejectsFramesBeyondTheSequenceAndNonPedestrianResults) {
  const mot::MotFile gt =
      mot::ParseMotText(GtRow(1, 1, 0, 0), "gt.txt", mot::MotFileKind::kGroundTruth);
  const mot::MotFile res =
      mot::ParseMotText("1,1,0,0,50,100,1,-1,-1,-1\n6,1,0,0,50,100,1,-1,-1,-1\n", "res.txt",
                        mot::MotFileKind::kResult);
  try {
    PreprocessSequence(gt, res, 5, Benchmark::kMOT17, "s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "res.txt:2: frame 6 is beyond the sequence length 5");
  }
  const mot::MotFile car =
      mot::ParseMotText("1,1,0,0,50,100,1,3\n", "car.txt", mot::MotFileKind::kResult);
  try {
    PreprocessSequence(gt, car, 5, Benchmark::kMOT17, "s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "car.txt:1: class 3 in column 8: only pedestrians (class 1 or -1) can be evaluated");
  }
}

}  // namespace
}  // namespace ldt::metrics
