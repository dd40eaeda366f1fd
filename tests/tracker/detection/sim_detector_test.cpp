#include <gtest/gtest.h>

#include "common/error.h"
#include "tracker/detection/sim_detector.h"

using namespace ldt::tracker;

namespace {

GroundTruthObject Person(int id, double visibility, double height = 200.0) {
  GroundTruthObject o;
  o.id = id;
  o.full_box = Box{100, 100, height * 0.4, height};
  o.visible_box = Box{100, 100, height * 0.4, height * std::max(visibility, 0.01)};
  o.visibility = visibility;
  o.distance_m = 4.0;
  return o;
}

SimFrame Frame(int index, std::vector<GroundTruthObject> objects, double lighting = 1.0) {
  SimFrame f;
  f.objects = std::move(objects);
  f.lighting = lighting;
  f.frame_index = index;
  f.camera = "cam_front";
  return f;
}

bool SameDetections(const std::vector<Detection>& a, const std::vector<Detection>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].box.left != b[k].box.left || a[k].box.top != b[k].box.top ||
        a[k].box.width != b[k].box.width || a[k].box.height != b[k].box.height ||
        a[k].score != b[k].score)
      return false;
  return true;
}

}  // namespace

TEST(SimDetector, DeterministicAndIndependentOfCallOrder) {
  const SimDetector detector(SimDetectorConfig{});
  const std::vector<GroundTruthObject> people = {Person(1, 1.0), Person(2, 0.4), Person(3, 0.7)};
  std::vector<std::vector<Detection>> forward, backward(50);
  for (int f = 0; f < 50; ++f) forward.push_back(detector.Detect(Frame(f, people)));
  for (int f = 49; f >= 0; --f) backward[f] = detector.Detect(Frame(f, people));
  for (int f = 0; f < 50; ++f) EXPECT_TRUE(SameDetections(forward[f], backward[f])) << f;
  // another camera or seed gives other draws
  SimFrame other = Frame(3, people);
  other.camera = "cam_left";
  SimDetectorConfig c2;
  c2.seed = 2;
  bool any_difference = false;
  for (int f = 0; f < 20; ++f) {
    SimFrame o = Frame(f, people);
    o.camera = "cam_left";
    any_difference |= !SameDetections(detector.Detect(o), forward[f]);
    any_difference |= !SameDetections(SimDetector(c2).Detect(Frame(f, people)), forward[f]);
  }
  EXPECT_TRUE(any_difference);
}

TEST(SimDetector, DetectionRatesFollowTheModel) {
  SimDetectorConfig c;
  c.false_positives_per_frame = 0.0;
  const SimDetector detector(c);
  const int frames = 4000;
  int visible_hits = 0, hidden_hits = 0, dark_hits = 0, small_hits = 0;
  for (int f = 0; f < frames; ++f) {
    visible_hits += static_cast<int>(detector.Detect(Frame(f, {Person(1, 1.0)})).size());
    hidden_hits += static_cast<int>(detector.Detect(Frame(f, {Person(2, 0.05)})).size());
    dark_hits += static_cast<int>(detector.Detect(Frame(f, {Person(3, 1.0)}, 0.05)).size());
    small_hits += static_cast<int>(detector.Detect(Frame(f, {Person(4, 1.0, 15.0)})).size());
  }
  EXPECT_NEAR(visible_hits / double(frames), 0.98, 0.01);
  EXPECT_LT(hidden_hits / double(frames), 0.05);
  EXPECT_LT(dark_hits / double(frames), 0.05);
  EXPECT_LT(small_hits / double(frames), 0.2);
  EXPECT_NEAR(detector.DetectionProbability(Person(1, 1.0), 1.0), 0.98, 1e-3);
}

TEST(SimDetector, FalsePositiveRateAndScoreRanges) {
  const SimDetector detector(SimDetectorConfig{});
  const int frames = 10000;
  int fp = 0;
  for (int f = 0; f < frames; ++f) {
    for (const Detection& d : detector.Detect(Frame(f, {}))) {
      ++fp;
      EXPECT_GE(d.score, 0.1);
      EXPECT_LE(d.score, 0.6);
      EXPECT_GE(d.box.height, 40.0);
      EXPECT_LE(d.box.Right(), 640.0 + 1e-9);
      EXPECT_LE(d.box.Bottom(), 480.0 + 1e-9);
    }
  }
  EXPECT_NEAR(fp / double(frames), 0.3, 0.02);
  // true scores lie in [0.3, 1]; occluded people score lower on average
  SimDetectorConfig c;
  c.false_positives_per_frame = 0.0;
  const SimDetector clean(c);
  double visible_sum = 0, occluded_sum = 0;
  int visible_n = 0, occluded_n = 0, occluded_low = 0;
  for (int f = 0; f < 2000; ++f) {
    for (const Detection& d : clean.Detect(Frame(f, {Person(1, 1.0)}))) {
      EXPECT_GE(d.score, 0.3);
      EXPECT_LE(d.score, 1.0);
      visible_sum += d.score, ++visible_n;
    }
    for (const Detection& d : clean.Detect(Frame(f, {Person(2, 0.35)}))) {
      occluded_sum += d.score, ++occluded_n;
      occluded_low += d.score < 0.5;
    }
  }
  EXPECT_GT(visible_sum / visible_n, occluded_sum / occluded_n + 0.05);
  EXPECT_GT(occluded_low, occluded_n / 20);  // about 10 % at visibility 0.35: ByteTrack's low stage
}

TEST(SimDetector, OccludedBoxesLeanTowardTheVisiblePart) {
  SimDetectorConfig c;
  c.false_positives_per_frame = 0.0;
  c.position_sigma = 0.0;
  c.size_sigma = 0.0;
  const SimDetector detector(c);
  GroundTruthObject o = Person(1, 0.3);
  o.visible_box = Box{100, 100, 80, 60};  // only the upper 60 px of a 200 px person
  for (int f = 0; f < 50; ++f) {
    const auto dets = detector.Detect(Frame(f, {o}));
    if (dets.empty()) continue;
    // pull = 0.8 * (0.6 - 0.3) / 0.6 = 0.4: bottom 300 -> 300 + 0.4 * (160 - 300) = 244
    EXPECT_NEAR(dets[0].box.Bottom(), 244.0, 1e-9);
    EXPECT_NEAR(dets[0].box.top, 100.0, 1e-9);
    return;
  }
  FAIL() << "never detected";
}

TEST(SimDetector, RejectsBadConfig) {
  SimDetectorConfig c;
  c.p_max = 1.2;
  try {
    SimDetector d(c);
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "sim_detector.p_max must be in [0, 1]");
  }
}
