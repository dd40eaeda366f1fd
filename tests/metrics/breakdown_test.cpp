// Breakdowns by ground-truth attribute bins and the per-person timeline.
#include "metrics/breakdown.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "metrics/timeline_plot.h"
#include "tests/metrics/metrics_test_util.h"

namespace ldt::metrics {
namespace {

using testing::GtRow;
using testing::ResRow;

const BinStats& Bin(const std::vector<BinStats>& bins, const std::string& group,
                    const std::string& bin) {
  for (const auto& b : bins)
    if (b.group == group && b.bin == bin) return b;
  throw std::runtime_error("no bin " + group + "/" + bin);
}

// gt 1 in frames 1..4 (visibility 0.9, 0.5, 0.2, 0.9), tracked by 10 in 1-2, missed in 3, by 20 in
// 4
struct Fixture {
  mot::MotFile gt = mot::ParseMotText(
      GtRow(1, 1, 0, 0, 50, 100, 1, 1, 0.9) + GtRow(2, 1, 0, 0, 50, 100, 1, 1, 0.5) +
          GtRow(3, 1, 0, 0, 50, 100, 1, 1, 0.2) + GtRow(4, 1, 0, 0, 50, 100, 1, 1, 0.9) +
          GtRow(3, 2, 300, 0),
      "gt.txt", mot::MotFileKind::kGroundTruth);
  mot::MotFile res = mot::ParseMotText(
      ResRow(1, 10, 0, 0) + ResRow(2, 10, 5, 0) + ResRow(3, 30, 300, 0) + ResRow(4, 20, 0, 0),
      "res.txt", mot::MotFileKind::kResult);
  SequenceData data = PreprocessSequence(gt, res, 4, Benchmark::kMOT17, "seq");
  ClearDetail detail;
  Fixture() { EvaluateClear(data, &detail); }
};

TEST(Breakdown, VisibilityBinsFromTheGtColumnUseTheFullMatching) {
  Fixture f;
  const auto bins = ComputeBreakdown(f.data, f.detail, f.gt, nullptr);
  const BinStats& high = Bin(bins, "visibility", "[0.7,1.0]");
  EXPECT_EQ(high.gt_rows, 3);  // gt 1 frames 1 and 4, gt 2 frame 3
  EXPECT_EQ(high.TP, 3);
  EXPECT_EQ(high.IDSW, 1);  // frame 4: 10 -> 20
  EXPECT_DOUBLE_EQ(high.Recall(), 1.0);
  const BinStats& mid = Bin(bins, "visibility", "[0.4,0.7)");
  EXPECT_EQ(mid.gt_rows, 1);
  EXPECT_EQ(mid.TP, 1);
  EXPECT_NEAR(mid.Motp(), 45.0 / 55.0, 1e-12);  // shifted by 5 px
  const BinStats& low = Bin(bins, "visibility", "[0.1,0.4)");
  EXPECT_EQ(low.gt_rows, 1);
  EXPECT_EQ(low.FN, 1);
  EXPECT_DOUBLE_EQ(low.Recall(), 0.0);
  // without attributes the other groups stay empty
  EXPECT_EQ(Bin(bins, "pose", "walk").gt_rows, 0);
}

TEST(Breakdown, AttributeCsvBins) {
  Fixture f;
  const AttributeTable table = ParseAttributeCsv(
      "frame,id,visibility,occluder,lighting,pose,distance\n"
      "1,1,0.95,none,0.9,walk,3.0\n2,1,0.45,person,0.5,walk,3.1\n3,1,0.15,scene,0.1,stand,3.2\n"
      "4,1,0.8,border,0.2,sit,3.3\n3,2,1.0,none,0.1,bend,5\n",
      "extra.csv");
  const auto bins = ComputeBreakdown(f.data, f.detail, f.gt, &table);
  EXPECT_EQ(Bin(bins, "occluder", "person").TP, 1);
  EXPECT_EQ(Bin(bins, "occluder", "scene").FN, 1);
  EXPECT_EQ(Bin(bins, "occluder", "border").IDSW, 1);
  EXPECT_EQ(Bin(bins, "occluder", "none").gt_rows, 2);
  EXPECT_EQ(Bin(bins, "lighting", "dark").gt_rows, 3);  // 0.1, 0.2, 0.1
  EXPECT_EQ(Bin(bins, "lighting", "dim").gt_rows, 1);
  EXPECT_EQ(Bin(bins, "lighting", "bright").gt_rows, 1);
  EXPECT_EQ(Bin(bins, "pose", "walk").TP, 2);
  EXPECT_EQ(Bin(bins, "pose", "stand").FN, 1);
  EXPECT_EQ(Bin(bins, "visibility", "[0.7,1.0]").gt_rows, 3);
  const auto combined = CombineBreakdowns({bins, bins});
  EXPECT_EQ(Bin(combined, "pose", "walk").TP, 4);
}

TEST(Breakdown, AttributeCsvErrors) {
  const auto error = [](const std::string& text) {
    try {
      ParseAttributeCsv(text, "extra.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("frame,visibility\n1,0.5\n"),
            "extra.csv:1: header needs the columns frame and id");
  EXPECT_EQ(error("frame,id,pose\n1,1,run\n"),
            "extra.csv:2: pose 'run' is not one of walk, stand, sit, bend, gesture");
  EXPECT_EQ(error("frame,id,occluder\n1,1,wall\n"),
            "extra.csv:2: occluder 'wall' is not one of none, person, scene, robot, border");
  // every value the dataset writer produces is accepted
  EXPECT_EQ(error("frame,id,occluder,pose\n1,1,robot,gesture\n"), "");
  EXPECT_EQ(error("frame,id,lighting\n1,1\n"),
            "extra.csv:2: malformed row: 2 fields, header has 3");
  EXPECT_EQ(error("frame,id,lighting\n1,1,x\n"),
            "extra.csv:2: lighting 'x' is not a finite number");
}

// Issue 13 case 6: a 100-million-frame sequence with three rows is drawn from its rows
TEST(Timeline, AHugeSequenceIsDrawnFromItsRows) {
  const mot::MotFile gt = mot::ParseMotText(GtRow(1, 1, 0, 0) + GtRow(100000000, 1, 0, 0), "gt.txt",
                                            mot::MotFileKind::kGroundTruth);
  const mot::MotFile res =
      mot::ParseMotText(ResRow(1, 10, 0, 0), "res.txt", mot::MotFileKind::kResult);
  const SequenceData data = PreprocessSequence(gt, res, 100000000, Benchmark::kMOT17, "seq");
  ClearDetail detail;
  EvaluateClear(data, &detail);
  const Timeline tl = BuildTimeline(data, detail);
  EXPECT_EQ(tl.num_frames, 100000000);
  ASSERT_EQ(tl.events.size(), 1u);
  EXPECT_EQ(tl.events[0].size(), 2u);
  EXPECT_EQ(tl.At(0, 0), TimelineState::kTracked);
  EXPECT_EQ(tl.At(0, 5000), TimelineState::kAbsent);
  EXPECT_EQ(tl.At(0, 99999999), TimelineState::kMissed);
  const cv::Mat img = cv::imdecode(RenderTimelinePng(tl, "seq"), cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, 70 + 1600 + 10);  // one pixel column per 62,500 frames
  const int y = 44 + 5;
  EXPECT_EQ(img.at<cv::Vec3b>(y, 70), cv::Vec3b(60, 170, 60));           // tracked, frame 1
  EXPECT_EQ(img.at<cv::Vec3b>(y, 70 + 800), cv::Vec3b(255, 255, 255));   // absent
  EXPECT_EQ(img.at<cv::Vec3b>(y, 70 + 1599), cv::Vec3b(170, 170, 170));  // missed, last frame
}

TEST(Timeline, StatesAndPng) {
  Fixture f;
  const Timeline tl = BuildTimeline(f.data, f.detail);
  ASSERT_EQ(tl.gt_ids.size(), 2u);
  EXPECT_EQ(tl.At(0, 0), TimelineState::kTracked);
  EXPECT_EQ(tl.At(0, 2), TimelineState::kMissed);
  EXPECT_EQ(tl.At(0, 3), TimelineState::kSwitched);
  EXPECT_EQ(tl.At(1, 0), TimelineState::kAbsent);
  EXPECT_EQ(tl.At(1, 2), TimelineState::kTracked);
  const auto png = RenderTimelinePng(tl, "seq");
  const cv::Mat img = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.rows, 44 + 2 * 10 + 20);
}

}  // namespace
}  // namespace ldt::metrics
