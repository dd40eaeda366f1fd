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
  // what a well lit image shows of a person: clear contrast, little noise (grey levels)
  o.luminance = 120.0;
  o.background_luminance = 80.0;
  o.contrast = 45.0;
  o.noise = 1.5;
  return o;
}

// the same person as the image shows it with contrast `contrast` and noise sigma `noise`
GroundTruthObject Seen(int id, double contrast, double noise) {
  GroundTruthObject o = Person(id, 1.0);
  o.contrast = contrast;
  o.noise = noise;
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
    dark_hits += static_cast<int>(detector.Detect(Frame(f, {Seen(3, 3.0, 1.2)})).size());
    small_hits += static_cast<int>(detector.Detect(Frame(f, {Person(4, 1.0, 15.0)})).size());
  }
  EXPECT_NEAR(visible_hits / double(frames), 0.98, 0.01);
  EXPECT_LT(hidden_hits / double(frames), 0.05);
  EXPECT_LT(dark_hits / double(frames), 0.05);
  EXPECT_LT(small_hits / double(frames), 0.2);
  EXPECT_NEAR(detector.DetectionProbability(Person(1, 1.0), 1.0), 0.98, 1e-3);
}

TEST(SimDetector, ImageTermReadsWhatTheImageShowsNotTheLightLevel) {
  SimDetectorConfig c;
  c.false_positives_per_frame = 0.0;
  const SimDetector detector(c);
  // well lit, fully visible, tall: 0.98 whatever the frame's nominal light level says
  EXPECT_NEAR(detector.DetectionProbability(Person(1, 1.0), 1.0), 0.98, 2e-3);
  EXPECT_NEAR(detector.DetectionProbability(Person(1, 1.0), 0.05), 0.98, 2e-3);
  // a dark scene that the auto-exposure brightened: the contrast is back, noise about 8x
  EXPECT_GT(detector.DetectionProbability(Seen(1, 40.0, 8.0), 0.12), 0.95);
  // the same scene without compensation: a few grey levels of contrast: missed
  EXPECT_LT(detector.DetectionProbability(Seen(1, 3.0, 0.3), 0.12), 0.02);
  // drowned in gain noise: contrast half the noise sigma
  EXPECT_LT(detector.DetectionProbability(Seen(1, 10.0, 20.0), 1.0), 0.05);
  // no visible pixels (all zeros): nothing to detect
  EXPECT_LT(detector.DetectionProbability(Seen(1, 0.0, 0.0), 1.0), 1e-3);
  // a clean render (no noise): the noise floor keeps the ratio finite
  EXPECT_NEAR(detector.DetectionProbability(Seen(1, 45.0, 0.0), 1.0), 0.98, 2e-3);
  // sampled rates and scores: the dark-noisy person is found less often and scores lower
  int lit_hits = 0, noisy_hits = 0;
  double lit_score = 0, noisy_score = 0;
  for (int f = 0; f < 4000; ++f) {
    for (const Detection& d : detector.Detect(Frame(f, {Person(1, 1.0)})))
      lit_score += d.score, ++lit_hits;
    for (const Detection& d : detector.Detect(Frame(f, {Seen(2, 11.0, 6.0)})))
      noisy_score += d.score, ++noisy_hits;
  }
  EXPECT_NEAR(lit_hits / 4000.0, 0.98, 0.01);
  EXPECT_LT(noisy_hits, lit_hits * 0.8);
  ASSERT_GT(noisy_hits, 0);
  EXPECT_GT(lit_score / lit_hits, noisy_score / noisy_hits + 0.03);
}

TEST(SimDetector, WithoutImageMeasurementFallsBackToFrameLighting) {
  SimDetectorConfig c;
  c.false_positives_per_frame = 0.0;
  const SimDetector detector(c);
  GroundTruthObject o = Person(1, 1.0);
  o.luminance = o.background_luminance = o.contrast = o.noise =
      -1.0;  // a dataset without the columns
  ASSERT_FALSE(o.HasImageMeasurement());
  EXPECT_NEAR(detector.DetectionProbability(o, 1.0), 0.98, 1e-3);
  EXPECT_LT(detector.DetectionProbability(o, 0.05), 0.05);
  EXPECT_NEAR(detector.ImageQuality(o, 0.2), 0.5, 1e-9);  // lighting_mid
  int dark_hits = 0;
  for (int f = 0; f < 2000; ++f)
    dark_hits += static_cast<int>(detector.Detect(Frame(f, {o}, 0.05)).size());
  EXPECT_LT(dark_hits, 100);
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
    EXPECT_EQ(std::string(e.what()), "sim_detector.p_max: must be in [0, 1], got 1.2");
  }
  const auto message = [](const SimDetectorConfig& bad) {
    try {
      SimDetector d(bad);
    } catch (const ldt::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SimDetectorConfig a;
  a.contrast_scale = 0.0;
  EXPECT_EQ(message(a), "sim_detector.contrast_scale: must be > 0, got 0");
  SimDetectorConfig b;
  b.contrast_mid = -1.0;
  EXPECT_EQ(message(b), "sim_detector.contrast_mid: must be >= 0, got -1");
  SimDetectorConfig s;
  s.snr_scale = -0.1;
  EXPECT_EQ(message(s), "sim_detector.snr_scale: must be > 0, got -0.1");
  SimDetectorConfig m;
  m.snr_mid = -0.5;
  EXPECT_EQ(message(m), "sim_detector.snr_mid: must be >= 0, got -0.5");
  SimDetectorConfig n;
  n.noise_floor = 0.0;
  EXPECT_EQ(message(n), "sim_detector.noise_floor: must be > 0, got 0");
}
