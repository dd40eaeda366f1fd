#include <gtest/gtest.h>

#include <map>
#include <set>

#include "common/error.h"
#include "tests/tracker/synthetic_sequence.h"
#include "tracker/bytetrack/bytetrack_tracker.h"

using namespace ldt::tracker;
using ldt::tracker::testing::LinearPerson;
using ldt::tracker::testing::PeopleDetections;

namespace {

// One person walking right; its detection score drops to 0.3 (partly occluded) in frames 10..14.
std::map<int, std::vector<int>> RunLowScoreSequence(const ByteTrackConfig& config) {
  ByteTracker tracker(config);
  const LinearPerson p{1, Box{100, 150, 40, 100}, 4.0, 0.0, {}};
  const LinearPerson other{2, Box{450, 140, 44, 110}, -2.0, 0.0, {}};
  std::map<int, std::vector<int>> ids_by_frame;
  for (int frame = 0; frame < 25; ++frame) {
    const bool low = frame >= 10 && frame < 15;
    std::vector<Detection> dets = PeopleDetections({p}, frame, low ? 0.3 : 0.9);
    const auto o = PeopleDetections({other}, frame, 0.85);
    dets.insert(dets.end(), o.begin(), o.end());
    FrameInput in;
    in.detections = dets;
    in.frame_index = frame;
    for (const Track& t : tracker.Update(in))
      if (IoU(t.box, ldt::tracker::testing::PersonBox(p, frame)) > 0.5)
        ids_by_frame[frame].push_back(t.id);
  }
  return ids_by_frame;
}

}  // namespace

TEST(ByteTrack, RecoversLowScoreDetections) {
  const auto ids = RunLowScoreSequence(ByteTrackConfig{});
  std::set<int> all;
  for (int frame = 0; frame < 25; ++frame) {
    ASSERT_EQ(ids.count(frame), 1u) << "person not tracked in frame " << frame;
    ASSERT_EQ(ids.at(frame).size(), 1u);
    all.insert(ids.at(frame)[0]);
  }
  EXPECT_EQ(all, std::set<int>{1});
}

TEST(ByteTrack, WithoutTheLowScoreStageTheTrackIsLost) {
  // raising low_thresh above 0.3 discards those detections: no output in frames 10..14
  ByteTrackConfig c;
  c.low_thresh = 0.35;
  const auto ids = RunLowScoreSequence(c);
  for (int frame = 10; frame < 15; ++frame) EXPECT_EQ(ids.count(frame), 0u) << frame;
  // the lost track is re-found (same id) when high scores return
  ASSERT_EQ(ids.count(16), 1u);
  EXPECT_EQ(ids.at(16)[0], ids.at(5)[0]);
}

TEST(ByteTrack, NewTracksNeedTrackThreshPlusMargin) {
  ByteTracker tracker(ByteTrackConfig{});
  FrameInput in;
  in.detections.push_back(Detection{Box{10, 10, 40, 100}, 0.55, 1, {}});  // above 0.5, below 0.6
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(tracker.Update(in).empty());
}

TEST(ByteTrack, RejectsBadConfig) {
  ByteTrackConfig c;
  c.low_thresh = 0.6;
  try {
    c.Validate();
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "bytetrack.low_thresh: must be below bytetrack.track_thresh, got 0.6 and 0.5");
  }
}

TEST(ByteTrack, PixelInclusiveIoUIsCythonBbox) {
  // (0,0)-(10,10) against (5,0)-(15,10): cython_bbox counts 6 x 11 px of overlap in 11 x 11 boxes
  EXPECT_DOUBLE_EQ(PixelInclusiveIoU(Box{0, 0, 10, 10}, Box{5, 0, 10, 10}), 66.0 / 176.0);
  EXPECT_DOUBLE_EQ(IoU(Box{0, 0, 10, 10}, Box{5, 0, 10, 10}), 50.0 / 150.0);
  // boxes one pixel apart still touch under the inclusive convention
  EXPECT_GT(PixelInclusiveIoU(Box{0, 0, 10, 10}, Box{10.5, 0, 10, 10}), 0.0);
  EXPECT_EQ(PixelInclusiveIoU(Box{0, 0, 10, 10}, Box{11, 0, 10, 10}), 0.0);
}

namespace {

// one confident detection in frames 1-5 and again from frame `back`; returns the id per frame
std::map<int, int> ReturningPersonIds(int back) {
  ByteTrackConfig config;
  config.track_buffer =
      2;  // at 30 frames/s: a lost track is removed after 2 frames without a match
  ByteTracker tracker(config);
  std::map<int, int> ids;
  for (int frame = 1; frame <= back + 3; ++frame) {
    FrameInput in;
    if (frame <= 5 || frame >= back)
      in.detections.push_back(Detection{Box{100, 100, 40, 100}, 0.9, 1, {}});
    for (const Track& t : tracker.Update(in)) ids[frame] = t.id;
  }
  return ids;
}

}  // namespace

TEST(ByteTrack, ARemovedTrackCanBeReFoundInTheNextFrameAsInTheOfficialUpdate) {
  // lost after frame 5 (last update), removed in frame 8 (8 - 5 > 2): the official update keeps it
  // in the lost list until frame 9, so a detection in frame 9 re-finds it with its old id
  const std::map<int, int> in_time = ReturningPersonIds(9);
  ASSERT_TRUE(in_time.count(5) && in_time.count(9));
  EXPECT_EQ(in_time.at(9), in_time.at(5));
  // one frame later it is gone: the detection starts a new track (reported from its second frame)
  const std::map<int, int> late = ReturningPersonIds(10);
  ASSERT_TRUE(late.count(11));
  EXPECT_NE(late.at(11), late.at(5));
}

TEST(ByteTrack, AScoreEqualToTrackThreshIsNeitherHighNorLow) {
  // the official split is score > track_thresh (high) and 0.1 < score < track_thresh (low)
  ByteTrackConfig config;
  ByteTracker tracker(config);
  FrameInput in;
  in.detections.push_back(Detection{Box{100, 100, 40, 100}, 0.9, 1, {}});
  ASSERT_EQ(tracker.Update(in).size(), 1u);
  in.detections[0].score = config.track_thresh;  // ignored: the track is lost, nothing reported
  EXPECT_TRUE(tracker.Update(in).empty());
  in.detections[0].score = 0.3;  // a low-score detection keeps a tracked track, not a lost one
  EXPECT_TRUE(tracker.Update(in).empty());
}
