// The run config file of `ldtrack run --config`: values land in the right struct, unknown keys and
// bad values are errors that name the key path.
#include <gtest/gtest.h>

#include "common/config_fields.h"
#include "common/error.h"
#include "scenarios/run/run_config.h"

namespace ldt::scenarios {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseRunConfig(text, "tune.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunConfig, ReadsEverySection) {
  const RunConfig c = ParseRunConfig(
      "sort: {max_age: 4, iou_threshold: 0.25}\n"
      "deepsort: {n_init: 2, reid_weights: ''}\n"
      "bytetrack: {track_thresh: 0.6, fuse_score: false}\n"
      "ldtrack: {sigma_cls: 0.35, n_reid: 8}\n"
      "sim_detector: {p_max: 0.9}\n"
      "hog: {upscale: 2.0}\n",
      "tune.yaml");
  EXPECT_EQ(c.trackers.sort.max_age, 4);
  EXPECT_DOUBLE_EQ(c.trackers.sort.iou_threshold, 0.25);
  EXPECT_EQ(c.trackers.sort.min_hits, 3);  // untouched default
  EXPECT_EQ(c.trackers.deepsort.n_init, 2);
  EXPECT_EQ(c.trackers.deepsort.reid_weights, "");
  EXPECT_DOUBLE_EQ(c.trackers.bytetrack.track_thresh, 0.6);
  EXPECT_FALSE(c.trackers.bytetrack.fuse_score);
  EXPECT_TRUE(c.ldtrack.Any());
  EXPECT_DOUBLE_EQ(c.ldtrack.sigma_cls.value(), 0.35);
  EXPECT_EQ(c.ldtrack.n_reid.value(), 8);
  EXPECT_DOUBLE_EQ(c.sim_detector.p_max, 0.9);
  EXPECT_DOUBLE_EQ(c.hog.upscale, 2.0);
}

TEST(RunConfig, PrintedReferenceIsAConfigThatKeepsEveryDefault) {
  const std::string reference = RunConfigReference();
  for (const char* line : {"sort:\n  max_age: 1  # >= 0; frames a track survives",
                           "\nbytetrack:\n  track_thresh: 0.5  # in [0, 1]; ",
                           "\nldtrack:\n  # sigma_cls:   # in (0, 1); ",
                           "\n  reid_weights: \"default\"  # appearance source",
                           "\nhog:\n  hit_threshold: 0  # SVM margin"}) {
    EXPECT_NE(reference.find(line), std::string::npos) << line << "\n" << reference;
  }
  // the reference parses back to the defaults, field by field
  const RunConfig back = ParseRunConfig(reference, "reference.yaml");
  const RunConfig defaults;
  const auto values = [](const auto& section) {
    std::vector<std::string> v;
    for (const FieldDoc& d : FieldDocs(section)) v.push_back(d.name + "=" + d.value);
    return v;
  };
  EXPECT_EQ(values(back.trackers.sort), values(defaults.trackers.sort));
  EXPECT_EQ(values(back.trackers.deepsort), values(defaults.trackers.deepsort));
  EXPECT_EQ(values(back.trackers.bytetrack), values(defaults.trackers.bytetrack));
  EXPECT_EQ(values(back.sim_detector), values(defaults.sim_detector));
  EXPECT_EQ(values(back.hog), values(defaults.hog));
  EXPECT_FALSE(back.ldtrack.Any());
  EXPECT_EQ(back.trackers.ldtrack_weights, defaults.trackers.ldtrack_weights);
}

TEST(RunConfig, EmptyFileKeepsDefaults) {
  const RunConfig c = ParseRunConfig("", "tune.yaml");
  EXPECT_EQ(c.trackers.sort.max_age, 1);
  EXPECT_EQ(c.trackers.deepsort.reid_weights, "default");
  EXPECT_FALSE(c.ldtrack.Any());
}

TEST(RunConfig, LdtrackWeightsAloneKeepTheWeightsThresholds) {
  const RunConfig c = ParseRunConfig("ldtrack: {weights: runs/x/small.pt}\n", "run.yaml");
  EXPECT_EQ(c.trackers.ldtrack_weights, "runs/x/small.pt");
  EXPECT_FALSE(c.ldtrack.Any());
  const RunConfig both = ParseRunConfig("ldtrack: {weights: a.pt, n_reid: 3}\n", "run.yaml");
  EXPECT_EQ(both.ldtrack.n_reid.value(), 3);
  // a key given replaces the weights' value, the others keep it
  tracker::ldtrack::TrackManagementConfig weights_json;
  weights_json.sigma_cls = 0.35;
  weights_json.sigma_iou = 0.4;
  const tracker::ldtrack::TrackManagementConfig applied = both.ldtrack.ApplyTo(weights_json);
  EXPECT_EQ(applied.n_reid, 3);
  EXPECT_DOUBLE_EQ(applied.sigma_cls, 0.35);
  EXPECT_DOUBLE_EQ(applied.sigma_iou, 0.4);
}

TEST(RunConfig, UnknownKeysAndBadValuesNameTheKey) {
  EXPECT_EQ(
      ErrorOf("sort:\n  max_agee: 3\n"),
      "tune.yaml:2: sort.max_agee: unknown key (known keys: max_age, min_hits, iou_threshold, "
      "min_detection_score)");
  EXPECT_NE(ErrorOf("kalman: {q: 1}\n")
                .find("kalman: unknown key (known keys: sort, deepsort, bytetrack, ldtrack, "
                      "sim_detector, hog)"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("bytetrack:\n  track_thresh: high\n").find("tune.yaml:2: bytetrack.track_thresh"),
      std::string::npos);
  EXPECT_NE(
      ErrorOf("ldtrack: {sigma_cls: 1.5}\n").find("ldtrack.sigma_cls: must be in (0, 1), got 1.5"),
      std::string::npos);
  EXPECT_NE(ErrorOf("sort: [1, 2]\n").find("sort: expected a mapping"), std::string::npos);
}

}  // namespace
}  // namespace ldt::scenarios
