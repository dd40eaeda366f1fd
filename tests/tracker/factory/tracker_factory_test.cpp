#include <gtest/gtest.h>

#include "common/error.h"
#include "tracker/factory/tracker_factory.h"

using namespace ldt::tracker;

TEST(TrackerFactory, BuildsEveryNamedTracker) {
  for (const std::string name : {"sort", "deepsort", "bytetrack"}) {
    const auto tracker = MakeTracker(name, TrackerConfigs{});
    ASSERT_NE(tracker, nullptr);
    EXPECT_EQ(tracker->Name(), name);
  }
}

TEST(TrackerFactory, UnknownNameListsValidOnes) {
  try {
    MakeTracker("kalmanator", TrackerConfigs{});
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown tracker 'kalmanator'"), std::string::npos) << what;
    EXPECT_NE(what.find("sort, deepsort, bytetrack"), std::string::npos) << what;
  }
}

TEST(TrackerFactory, MissingReidWeightsNamesTheFile) {
  TrackerConfigs configs;
  configs.deepsort.reid_weights = "/nonexistent/reid.pt";
  try {
    MakeTracker("deepsort", configs);
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/reid.pt: re-identification weights file missing");
  }
}

TEST(TrackerFactory, InvalidConfigIsReported) {
  TrackerConfigs configs;
  configs.bytetrack.track_buffer = -1;
  EXPECT_THROW(MakeTracker("bytetrack", configs), ldt::InputError);
}

TEST(TrackerFactory, ResetRestartsIds) {
  auto tracker = MakeTracker("bytetrack", TrackerConfigs{});
  FrameInput in;
  in.detections.push_back(Detection{Box{10, 10, 40, 100}, 0.9, 1, {}});
  ASSERT_EQ(tracker->Update(in).at(0).id, 1);
  tracker->Reset();
  in.detections[0].box.left = 300;
  EXPECT_EQ(tracker->Update(in).at(0).id, 1);
}
