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
      if (IoU(t.box, ldt::tracker::testing::PersonBox(p, frame)) > 0.5) ids_by_frame[frame].push_back(t.id);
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
    EXPECT_EQ(std::string(e.what()), "bytetrack.low_thresh must be below bytetrack.track_thresh");
  }
}
