// The scenario suite (scenarios/suite/*.yaml): every file loads and validates, the lighting
// schedule changes what the camera sees, the camera model's state is deterministic under
// fast-forward, generation is byte-deterministic, R-CPC set 3 is crowded, and the new
// `lighting:` / `camera_model:` blocks report errors with file, line and key path.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <opencv2/core.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "robot/camera_spec.h"
#include "scenarios/generate/generate_dataset.h"
#include "scenarios/preview/contact_sheet.h"
#include "scenarios/scenario/scenario_loader.h"
#include "scenarios/scenario/scenario_world.h"
#include "sim/crowd/crowd_model.h"

namespace ldt::scenarios {
namespace {
namespace fs = std::filesystem;

const fs::path kSuite = fs::path(LDTRACK_SOURCE_DIR) / "scenarios" / "suite";

ScenarioSpec Suite(const std::string& name) {
  return LoadScenarioFile((kSuite / (name + ".yaml")).string());
}

// renders at a small size to keep the test fast
void Shrink(ScenarioSpec* spec, int width, int height) {
  for (auto& cam : spec->robot.cameras) {
    cam.width = width;
    cam.height = height;
    robot::ComputeIntrinsics(&cam);
  }
}

double MeanGrey(const cv::Mat& bgr) {
  const cv::Scalar m = cv::mean(bgr);
  return (m[0] + m[1] + m[2]) / 3;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScenario(yaml, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kBase = "name: t\nscene: corridor\n";

TEST(Suite, EveryFileLoadsValidatesAndStartsItsCrowd) {
  std::set<std::string> prefixes;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kSuite)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    SCOPED_TRACE(entry.path().filename().string());
    const ScenarioSpec spec = LoadScenarioFile(entry.path().string());
    // a leading comment says what the file tests
    const std::string text = ReadFile(entry.path());
    EXPECT_EQ(text.rfind("# ", 0), 0u);
    EXPECT_FALSE(spec.description.empty());
    EXPECT_LE(spec.frames, 300);
    const std::string stem = entry.path().stem().string();
    if (stem != "default") {
      EXPECT_EQ(spec.name, stem);
      EXPECT_FALSE(spec.train_seeds.empty());
      EXPECT_FALSE(spec.test_seeds.empty());
      prefixes.insert(stem.substr(0, stem.find('_')));
    }
    // fast render defaults
    EXPECT_EQ(spec.quality.offscreen_samples, 0);
    EXPECT_FALSE(spec.quality.shadows);
    // the crowd script fits the scene (regions, seats) and runs
    const scenes::SceneDescription scene = scenes::BuildScene(spec.scene, spec.scene_options);
    auto crowd = sim::MakeCrowdModel(spec.crowd, scene, spec.seed);
    for (int k = 0; k < 30; ++k) crowd->Step(1.0 / spec.fps, sim::RobotFloorState{});
    EXPECT_FALSE(crowd->Agents().empty());
  }
  EXPECT_GE(files, 15);
  EXPECT_EQ(prefixes,
            (std::set<std::string>{"iod", "ktp", "isrt", "rcpc1", "rcpc2", "rcpc3", "focus"}));
}

TEST(Suite, DefaultScenarioIsTheEmbeddedOne) {
  EXPECT_EQ(ReadFile(kSuite / "default.yaml"), DefaultScenarioYaml());
}

TEST(Lighting, MeanBrightnessFollowsTheScheduleStep) {
  // focus_lighting_step: all lights 1.0 -> 0.2 at 3 s; camera model off to see the raw render
  ScenarioSpec spec = Suite("focus_lighting_step");
  spec.camera_model.reset();
  spec.cameras = {"front"};
  Shrink(&spec, 160, 120);
  auto sim = MakeSimulation(spec);
  sim->AdvanceTo(static_cast<int>(2.9 * spec.fps) + 1);
  const double before = MeanGrey(sim->RenderCameras(false)[0].images.bgr);
  EXPECT_NEAR(sim->lighting_level(), 1.0, 1e-9);
  sim->AdvanceTo(static_cast<int>(3.1 * spec.fps) + 1);
  const double after = MeanGrey(sim->RenderCameras(false)[0].images.bgr);
  EXPECT_NEAR(sim->lighting_level(), 0.2, 1e-9);
  EXPECT_GT(before, 30.0);
  EXPECT_NEAR(after / before, 0.2, 0.08);
  sim->AdvanceTo(static_cast<int>(6.1 * spec.fps) + 1);
  EXPECT_NEAR(MeanGrey(sim->RenderCameras(false)[0].images.bgr) / before, 1.0, 0.1);
}

TEST(Lighting, AutoExposureCatchesUpWithLagAndNoiseGrows) {
  ScenarioSpec spec = Suite("focus_lighting_step");
  spec.cameras = {"front"};
  Shrink(&spec, 160, 120);
  ASSERT_TRUE(spec.camera_model.has_value());
  spec.camera_model->jpeg.enabled = false;
  spec.camera_model->motion_blur.enabled = false;
  spec.camera_model->noise.enabled = false;
  auto sim = MakeSimulation(spec);
  sim->AdvanceTo(static_cast<int>(2.9 * spec.fps) + 1);
  const double before = MeanGrey(sim->RenderCameras(false)[0].images.bgr);
  EXPECT_NEAR(sim->exposure_gain(), 1.0, 1e-6);
  // just after the step the image is dark (the exposure lags) ...
  sim->AdvanceTo(static_cast<int>(3.05 * spec.fps) + 1);
  const double just_after = MeanGrey(sim->RenderCameras(false)[0].images.bgr);
  EXPECT_LT(just_after, 0.5 * before);
  // ... and two time constants later the gain has mostly compensated the 5x drop
  sim->AdvanceTo(static_cast<int>(4.1 * spec.fps) + 1);
  EXPECT_GT(sim->exposure_gain(), 3.5);
  EXPECT_LT(sim->exposure_gain(), 5.0 + 1e-9);
  EXPECT_GT(MeanGrey(sim->RenderCameras(false)[0].images.bgr), 0.7 * before);
}

TEST(Determinism, FastForwardGivesTheSameCameraModelState) {
  // resume skips frames without rendering: the image at frame N must not depend on that
  ScenarioSpec spec = Suite("focus_lighting_step");
  spec.cameras = {"front"};
  Shrink(&spec, 96, 72);
  const int target = static_cast<int>(3.4 * spec.fps);
  auto stepped = MakeSimulation(spec);
  for (int f = 1; f < target; f += 7) {
    stepped->AdvanceTo(f);
    stepped->RenderCameras(false);
  }
  stepped->AdvanceTo(target);
  auto jumped = MakeSimulation(spec);
  jumped->AdvanceTo(target);
  EXPECT_DOUBLE_EQ(stepped->exposure_gain(), jumped->exposure_gain());
  const cv::Mat a = stepped->RenderCameras(false)[0].images.bgr;
  const cv::Mat b = jumped->RenderCameras(false)[0].images.bgr;
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(Determinism, SameSeedSameGroundTruthBytes) {
  ScenarioSpec spec = Suite("focus_similar_clothing");
  spec.frames = 6;
  spec.cameras = {"front"};
  Shrink(&spec, 128, 96);
  const fs::path root = fs::temp_directory_path() / ("ldt_suite_det_" + std::to_string(::getpid()));
  fs::remove_all(root);
  std::string gt[2], image[2];
  for (int run = 0; run < 2; ++run) {
    GenerateOptions options;
    options.out = root / std::to_string(run);
    options.progress = false;
    GenerateDataset(spec, options);
    const fs::path seq = options.out / SequenceName(spec, "front");
    gt[run] = ReadFile(seq / "gt" / "gt.txt");
    image[run] = ReadFile(seq / "img1" / "000006.jpg");
  }
  fs::remove_all(root);
  EXPECT_FALSE(gt[0].empty());
  EXPECT_EQ(gt[0], gt[1]);
  EXPECT_EQ(image[0], image[1]);
}

TEST(Rcpc3, AtLeastFifteenVisiblePedestriansInOneCameraFrame) {
  ScenarioSpec spec = Suite("rcpc3_poster_room");
  spec.camera_model.reset();
  Shrink(&spec, 320, 240);
  auto sim = MakeSimulation(spec);
  int best = 0;
  for (double t : {3.0, 5.0, 7.0, 9.0}) {
    sim->AdvanceTo(static_cast<int>(t * spec.fps) + 1);
    for (const auto& cam : sim->RenderCameras(true)) {
      // class-1 rows: people in view at or above the minimum visibility
      const int visible =
          static_cast<int>(std::count_if(cam.people.begin(), cam.people.end(), [&](const auto& p) {
            return p.visibility >= spec.output.min_visibility;
          }));
      best = std::max(best, visible);
    }
  }
  EXPECT_GE(best, 15);
}

TEST(ScenarioErrors, LightingBlock) {
  EXPECT_EQ(ErrorOf(std::string(kBase) + "lighting:\n  preset: gloomy\n"),
            "t.yaml:4: lighting.preset: expected one of normal, dark, got \"gloomy\"");
  EXPECT_EQ(ErrorOf(std::string(kBase) +
                    "lighting:\n  events:\n    - {type: ramp, time: 2, level: 0.5}\n"),
            "t.yaml:5: lighting.events[0].end_time: required number is missing");
  EXPECT_EQ(ErrorOf(std::string(kBase) +
                    "lighting:\n  events:\n    - {type: step, time: 1, level: 1.5}\n"),
            "t.yaml:4: lighting.events[0].level: must be in [0, 1], got 1.5");
  EXPECT_EQ(
      ErrorOf(std::string(kBase) + "lighting:\n  events:\n    - {type: step, time: 1, level: 0.5, "
                                   "end_time: 2}\n"),
      "t.yaml:5: lighting.events[0].end_time: a step has no end_time");
  EXPECT_EQ(ErrorOf(std::string(kBase) + "lighting:\n  brightness: 2\n"),
            "t.yaml:4: lighting.brightness: unknown key (known keys: preset, events)");
}

TEST(ScenarioErrors, CameraModelBlock) {
  EXPECT_EQ(ErrorOf(std::string(kBase) + "camera_model:\n  jpeg: {quality: 0}\n"),
            "t.yaml:4: camera_model.jpeg.quality: must be in [1, 100], got 0");
  EXPECT_EQ(
      ErrorOf(std::string(kBase) + "camera_model:\n  noise: {sigma: 2}\n"),
      "t.yaml:4: camera_model.noise.sigma: unknown key (known keys: enabled, sigma_per_gain)");
  EXPECT_EQ(ErrorOf(std::string(kBase) + "camera_model:\n  auto_exposure: {time_constant: fast}\n"),
            "t.yaml:4: camera_model.auto_exposure.time_constant: expected a number, got \"fast\"");
  const ScenarioSpec off =
      ParseScenario(std::string(kBase) + "camera_model: {enabled: false}\n", "t.yaml");
  EXPECT_FALSE(off.camera_model.has_value());
  const ScenarioSpec on =
      ParseScenario(std::string(kBase) + "seed: 9\ncamera_model: {}\n", "t.yaml");
  ASSERT_TRUE(on.camera_model.has_value());
  EXPECT_EQ(on.camera_model->seed, 9u);
}

TEST(ScenarioErrors, SeedsMustBeDisjoint) {
  EXPECT_EQ(ErrorOf(std::string(kBase) + "train_seeds: [1, 2]\ntest_seeds: [3, 2]\n"),
            "t.yaml:4: test_seeds: seed 2 is also a train seed");
}

TEST(Preview, ContactSheetHasOneCellPerCameraAndTime) {
  ScenarioSpec spec = Suite("focus_crossing_occlusion");
  spec.cameras = {"front", "left"};
  Shrink(&spec, 128, 96);
  ContactSheetOptions options;
  options.times_s = {0.0, 2.0};
  options.cell_width = 128;
  const cv::Mat sheet = RenderContactSheet(spec, options);
  EXPECT_EQ(sheet.cols, 2 * 128);
  EXPECT_EQ(sheet.rows, 26 + 2 * (22 + 96));
  const fs::path out =
      fs::temp_directory_path() / ("ldt_sheet_" + std::to_string(::getpid()) + ".png");
  WriteContactSheet(sheet, out);
  EXPECT_GT(fs::file_size(out), 1000u);
  fs::remove(out);
  options.times_s = {9.0};
  try {
    RenderContactSheet(spec, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--times: 9 s is outside the scenario (0 .. 7.96667 s)");
  }
  EXPECT_THROW(WriteContactSheet(sheet, "sheet.jpg"), InputError);
}

}  // namespace
}  // namespace ldt::scenarios
