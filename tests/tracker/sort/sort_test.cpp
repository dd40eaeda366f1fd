#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "tests/tracker/synthetic_sequence.h"
#include "tracker/sort/sort_tracker.h"

using namespace ldt::tracker;
using ldt::tracker::testing::LinearPerson;
using ldt::tracker::testing::PeopleDetections;

namespace {

// Three people over 40 frames of 640 x 480: A walks right, B walks left and crosses A around
// frame 20 (B is lower and nearer, so their boxes overlap by IoU up to about 0.5), C stands at
// the right edge and is missed by the detector in frames 12 and 13.
std::vector<LinearPerson> GoldenPeople() {
  return {LinearPerson{1, Box{60, 100, 40, 100}, 8.0, 0.0, {}},
          LinearPerson{2, Box{380, 120, 44, 110}, -8.0, 0.5, {}},
          LinearPerson{3, Box{560, 200, 36, 90}, 0.0, 0.0, {}}};
}

std::string RunGoldenSequence() {
  SortTracker tracker(SortConfig{});
  std::ostringstream os;
  const auto people = GoldenPeople();
  for (int frame = 0; frame < 40; ++frame) {
    std::vector<Detection> dets = PeopleDetections(people, frame);
    if (frame == 12 || frame == 13) dets.pop_back();  // C missed
    FrameInput input;
    input.detections = dets;
    input.frame_index = frame;
    for (const Track& t : tracker.Update(input)) {
      char line[160];
      std::snprintf(line, sizeof(line), "%d,%d,%.3f,%.3f,%.3f,%.3f\n", frame, t.id, t.box.left,
                    t.box.top, t.box.width, t.box.height);
      os << line;
    }
  }
  return os.str();
}

}  // namespace

// Golden output (frame,id,left,top,width,height): written once with LDTRACK_UPDATE_GOLDEN=1 and
// checked by hand: ids 1, 2, 3 in the first three frames (frame_count <= min_hits), A and B keep
// ids 1 and 2 through the crossing, C (id 3) is dropped in frames 12-13 (max_age 1) and returns
// as id 4 in frame 14 and is reported once its hit streak reaches 3 (frame 17).
TEST(Sort, GoldenSyntheticSequence) {
  const std::filesystem::path golden =
      std::filesystem::path(LDTRACK_SOURCE_DIR) / "tests/tracker/golden/sort_three_people.txt";
  const std::string actual = RunGoldenSequence();
  if (std::getenv("LDTRACK_UPDATE_GOLDEN")) ldt::WriteFileAtomic(golden, actual);
  EXPECT_EQ(actual, ldt::ReadFile(golden));
}

TEST(Sort, ReportsOnlyAfterMinHitsOnceWarm) {
  SortTracker tracker(SortConfig{});
  const LinearPerson p{1, Box{100, 100, 40, 100}, 2.0, 0.0, {}};
  // frames 1..3 (frame_count <= min_hits) report at once; a track born later needs a hit streak
  // of 3 (sort.py counts hits after creation: reported from its 4th frame)
  for (int frame = 0; frame < 4; ++frame) {
    FrameInput in;
    in.detections = PeopleDetections({p}, frame);
    EXPECT_EQ(tracker.Update(in).size(), 1u);
  }
  const LinearPerson q{2, Box{400, 100, 40, 100}, 0.0, 0.0, {}};
  std::vector<size_t> counts;
  for (int frame = 4; frame < 8; ++frame) {
    FrameInput in;
    in.detections = PeopleDetections({p, q}, frame);
    counts.push_back(tracker.Update(in).size());
  }
  EXPECT_EQ(counts, (std::vector<size_t>{1, 1, 1, 2}));  // q: hit streak 3 at its 4th frame
}

TEST(Sort, RejectsBadConfig) {
  SortConfig c;
  c.iou_threshold = 1.5;
  try {
    SortTracker t(c);
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sort.iou_threshold: must be in [0, 1], got 1.5"),
              std::string::npos);
  }
}

TEST(Sort, NewTracksAreCreatedInSortPyOrder) {
  // sort.py creates new trackers from the detections no assignment touched first (index order),
  // then from those whose assigned pair fell below the threshold (in match order): here
  // detection 1 (untouched) gets id 2 before detection 0 (rejected pair) gets id 3.
  SortConfig config;
  config.min_hits = 0;
  SortTracker tracker(config);
  FrameInput first;
  first.detections = {Detection{Box{100, 100, 40, 100}, 0.9, 1, {}}};
  ASSERT_EQ(tracker.Update(first).size(), 1u);
  FrameInput second;
  // detection 0 overlaps the track a little (IoU ~0.08 < 0.3): the Hungarian step pairs it with
  // the track and the threshold rejects the pair; detection 1 is far away and untouched
  second.detections = {Detection{Box{130, 100, 40, 100}, 0.9, 1, {}},
                       Detection{Box{400, 100, 40, 100}, 0.9, 1, {}}};
  std::map<int, int> id_of_left;
  for (const Track& t : tracker.Update(second))
    id_of_left[static_cast<int>(std::lround(t.box.left))] = t.id;
  ASSERT_EQ(id_of_left.count(130), 1u);
  ASSERT_EQ(id_of_left.count(400), 1u);
  EXPECT_EQ(id_of_left.at(400), 2) << "untouched detection first";
  EXPECT_EQ(id_of_left.at(130), 3) << "then the detection of the rejected pair";
}
