#include <gtest/gtest.h>

#include <map>
#include <opencv2/core.hpp>
#include <set>

#include "common/error.h"
#include "tests/tracker/synthetic_sequence.h"
#include "tracker/deepsort/deepsort_tracker.h"
#include "tracker/sort/sort_tracker.h"

using namespace ldt::tracker;
using ldt::tracker::testing::LinearPerson;
using ldt::tracker::testing::PeopleDetections;

namespace {

// Person 1 walks right at 3 px/frame and is fully occluded (no detection) in frames 20..29;
// person 2 walks left far from it. Distinct appearance: 8-D embeddings on different axes.
std::vector<LinearPerson> OcclusionPeople() {
  return {LinearPerson{1, Box{100, 150, 40, 100}, 3.0, 0.0, {1, 0.1f, 0, 0, 0.05f, 0, 0, 0}},
          LinearPerson{2, Box{500, 160, 42, 104}, -1.0, 0.0, {0, 0, 1, 0.1f, 0, 0, 0.05f, 0}}};
}

// ids reported for ground-truth person `who` (matched by IoU > 0.5 to its true box) per frame
std::set<int> IdsOfPerson(Tracker& tracker, int who) {
  const auto people = OcclusionPeople();
  std::set<int> ids;
  for (int frame = 0; frame < 45; ++frame) {
    std::vector<Detection> dets = PeopleDetections(people, frame);
    if (frame >= 20 && frame < 30) dets.erase(dets.begin());  // person 1 hidden
    FrameInput in;
    in.detections = dets;
    in.frame_index = frame;
    for (const Track& t : tracker.Update(in))
      if (IoU(t.box, ldt::tracker::testing::PersonBox(people[who - 1], frame)) > 0.5)
        ids.insert(t.id);
  }
  return ids;
}

}  // namespace

TEST(DeepSort, KeepsIdThroughTenFrameOcclusionWhereSortSwitches) {
  DeepSortTracker deepsort(DeepSortConfig{}, nullptr);
  const std::set<int> deep_ids = IdsOfPerson(deepsort, 1);
  EXPECT_EQ(deep_ids.size(), 1u) << "DeepSORT gave person 1 several ids";
  SortTracker sort(SortConfig{});
  const std::set<int> sort_ids = IdsOfPerson(sort, 1);
  EXPECT_EQ(sort_ids.size(), 2u) << "SORT should start a new id after the occlusion";
  // the other person is undisturbed in both
  DeepSortTracker deepsort2(DeepSortConfig{}, nullptr);
  EXPECT_EQ(IdsOfPerson(deepsort2, 2).size(), 1u);
}

TEST(DeepSort, AppearanceGateRejectsAStrangerAtTheSamePlace) {
  // person 1 vanishes; a different-looking person appears at its predicted place: new id
  DeepSortTracker tracker(DeepSortConfig{}, nullptr);
  LinearPerson a{1, Box{100, 150, 40, 100}, 3.0, 0.0, {1, 0, 0, 0}};
  LinearPerson stranger = a;
  stranger.embedding = {0, 1, 0, 0};
  int id_a = 0;
  std::set<int> later;
  for (int frame = 0; frame < 30; ++frame) {
    FrameInput in;
    if (frame < 10)
      in.detections = PeopleDetections({a}, frame);
    else if (frame >= 15)
      in.detections = PeopleDetections({stranger}, frame);
    for (const Track& t : tracker.Update(in)) {
      if (frame < 10)
        id_a = t.id;
      else if (frame >= 15)
        later.insert(t.id);  // (frame 10 still reports the just-missed track 1)
    }
  }
  EXPECT_EQ(id_a, 1);
  ASSERT_FALSE(later.empty());
  EXPECT_EQ(later.count(1), 0u);
}

TEST(DeepSort, NeedsEmbeddingsOrImage) {
  DeepSortTracker tracker(DeepSortConfig{}, nullptr);
  FrameInput in;
  in.frame_index = 7;
  in.detections.push_back(Detection{Box{1, 2, 30, 60}, 0.9, 1, {}});
  try {
    tracker.Update(in);
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 7 has detections without embeddings"),
              std::string::npos);
  }
}

TEST(DeepSort, RejectsBadConfig) {
  DeepSortConfig c;
  c.gallery_budget = 0;
  try {
    c.Validate();
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "deepsort.gallery_budget: must be >= 1, got 0");
  }
}

namespace {

// one frame of detections, each with its own score and a 4-D embedding
FrameInput Frame(int index, const std::vector<Detection>& dets) {
  FrameInput in;
  in.frame_index = index;
  in.detections = dets;
  return in;
}

// the id of the reported track whose box overlaps `box` by IoU > 0.9 (0 if none)
int IdAt(const std::vector<Track>& tracks, const Box& box) {
  for (const Track& t : tracks)
    if (IoU(t.box, box) > 0.9) return t.id;
  return 0;
}

}  // namespace

TEST(DeepSort, NewTracksAreBornInDescendingScoreOrderAsAfterDeepSortAppsNms) {
  // deep_sort_app runs preprocessing.non_max_suppression even at nms_max_overlap = 1.0 (which
  // suppresses nothing) and keeps its pick order: descending score. So the higher-scored of two
  // new detections gets the lower id, whatever the detector's order.
  DeepSortTracker tracker(DeepSortConfig{}, nullptr);
  const Box a{100, 150, 40, 100}, b{400, 150, 40, 100};
  std::vector<Track> out;
  for (int frame = 0; frame < 3; ++frame)
    out = tracker.Update(
        Frame(frame, {Detection{a, 0.5, 1, {1, 0, 0, 0}}, Detection{b, 0.9, 1, {0, 1, 0, 0}}}));
  EXPECT_EQ(IdAt(out, b), 1);
  EXPECT_EQ(IdAt(out, a), 2);
}

TEST(DeepSort, UnmatchedDetectionsKeepMinCostMatchingsOrder) {
  // linear_assignment.min_cost_matching lists as unmatched first the columns the assignment left
  // out, then the assigned ones over max_distance (in row order); _initiate_track follows that
  // list. Frame 1: the tentative track from frame 0 overlaps neither detection, every IoU cost is
  // clipped to max_iou_distance + 1e-5 and the solver assigns it column 0 (a) over the gate, so b
  // (never assigned) is born first.
  DeepSortTracker tracker(DeepSortConfig{}, nullptr);
  const Box t{100, 150, 40, 100}, a{300, 150, 40, 100}, b{600, 150, 40, 100};
  tracker.Update(Frame(0, {Detection{t, 0.95, 1, {0, 0, 1, 0}}}));
  std::vector<Track> out;
  for (int frame = 1; frame < 4; ++frame)
    out = tracker.Update(
        Frame(frame, {Detection{a, 0.9, 1, {1, 0, 0, 0}}, Detection{b, 0.8, 1, {0, 1, 0, 0}}}));
  EXPECT_EQ(IdAt(out, b), 2);
  EXPECT_EQ(IdAt(out, a), 3);
}

TEST(DeepSort, NmsSuppressesByOverlapOfTheLowerScoredBoxWithPlusOnePixelAreas) {
  // preprocessing.non_max_suppression: overlap = (w + 1)(h + 1) intersection over the other box's
  // (w + 1)(h + 1) area, suppressed when > nms_max_overlap. Boxes that only touch (right edge of
  // one == left edge of the other) still overlap by one pixel column there.
  DeepSortConfig c;
  c.nms_max_overlap = 0.0;
  DeepSortTracker tracker(c, nullptr);
  const Box a{100, 150, 40, 100}, touching{140, 150, 40, 100}, apart{141.5, 150, 40, 100};
  std::vector<Track> out;
  for (int frame = 0; frame < 3; ++frame)
    out = tracker.Update(Frame(
        frame, {Detection{a, 0.9, 1, {1, 0, 0, 0}}, Detection{touching, 0.8, 1, {0, 1, 0, 0}}}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(IdAt(out, a), 1);
  DeepSortTracker tracker2(c, nullptr);
  for (int frame = 0; frame < 3; ++frame)
    out = tracker2.Update(
        Frame(frame, {Detection{a, 0.9, 1, {1, 0, 0, 0}}, Detection{apart, 0.8, 1, {0, 1, 0, 0}}}));
  EXPECT_EQ(out.size(), 2u);
}

TEST(DeepSort, MinDetectionHeightDropsShorterBoxes) {
  // deep_sort_app.create_detections skips bbox height < min_detection_height (equal is kept)
  DeepSortConfig c;
  c.min_detection_height = 100;
  DeepSortTracker tracker(c, nullptr);
  const Box tall{100, 150, 40, 100}, short_box{400, 150, 40, 99.5};
  std::vector<Track> out;
  for (int frame = 0; frame < 3; ++frame)
    out = tracker.Update(Frame(frame, {Detection{tall, 0.9, 1, {1, 0, 0, 0}},
                                       Detection{short_box, 0.9, 1, {0, 1, 0, 0}}}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(IdAt(out, tall), 1);
}

TEST(DeepSort, GalleryBudgetKeepsTheNewestFeatures) {
  // nn_budget = 1: the gallery holds only the last associated feature. The person's look changes
  // at frame 6 (IoU matching still follows it), then it is hidden for 5 frames and comes back with
  // the new look: the cascade matches it against the newest sample only.
  DeepSortConfig c;
  c.gallery_budget = 1;
  DeepSortTracker tracker(c, nullptr);
  LinearPerson p{1, Box{100, 150, 40, 100}, 2.0, 0.0, {1, 0, 0, 0}};
  std::set<int> ids;
  for (int frame = 0; frame < 20; ++frame) {
    if (frame == 6) p.embedding = {0, 1, 0, 0};
    if (frame >= 10 && frame < 15) {
      tracker.Update(Frame(frame, {}));
      continue;
    }
    for (const Track& t : tracker.Update(Frame(frame, PeopleDetections({p}, frame))))
      ids.insert(t.id);
  }
  EXPECT_EQ(ids, std::set<int>{1});
}

TEST(DeepSort, ConfirmedTrackIsDeletedAfterMaxAgeMisses) {
  // Track.mark_missed deletes a confirmed track once time_since_update > max_age, and the cascade
  // covers time_since_update 1..max_age (after predict). A track back after max_age - 1 misses is
  // re-found; after max_age misses it is still alive but its time_since_update is max_age + 1 on
  // its return, beyond the cascade, so it is deleted and the detection starts a new id.
  for (int gap : {3, 4}) {
    DeepSortConfig c;
    c.max_age = 4;
    DeepSortTracker tracker(c, nullptr);
    const Box box{100, 150, 40, 100};
    std::vector<Track> out;
    for (int frame = 0; frame < 5 + gap + 3; ++frame) {
      const bool hidden = frame >= 5 && frame < 5 + gap;
      out = tracker.Update(
          Frame(frame, hidden ? std::vector<Detection>{}
                              : std::vector<Detection>{Detection{box, 0.9, 1, {1, 0, 0, 0}}}));
    }
    EXPECT_EQ(IdAt(out, box), gap == 3 ? 1 : 2) << "gap " << gap;
  }
}
