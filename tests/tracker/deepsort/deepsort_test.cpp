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
      if (IoU(t.box, ldt::tracker::testing::PersonBox(people[who - 1], frame)) > 0.5) ids.insert(t.id);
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
    if (frame < 10) in.detections = PeopleDetections({a}, frame);
    else if (frame >= 15) in.detections = PeopleDetections({stranger}, frame);
    for (const Track& t : tracker.Update(in)) {
      if (frame < 10) id_a = t.id;
      else if (frame >= 15) later.insert(t.id);  // (frame 10 still reports the just-missed track 1)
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
    EXPECT_EQ(std::string(e.what()), "deepsort.gallery_budget must be >= 1, got 0");
  }
}
