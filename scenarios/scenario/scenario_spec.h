#pragma once
// A scenario: what a user writes in a scenario YAML file, validated and immutable.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "robot/base_motion.h"
#include "robot/robot_model.h"
#include "scenarios/scenario/expectation_spec.h"
#include "scenes/scene.h"
#include "sim/camera_model/camera_model.h"
#include "sim/crowd/crowd_spec.h"
#include "sim/lighting/lighting_schedule.h"
#include "sim/render/render_quality.h"

namespace ldt::scenarios {

/// The `output:` block: what a dataset writer writes.
struct OutputOptions {
  double min_visibility = 0.1;  // below it a person in view is a distractor (class 8, conf 0)
  int jpeg_quality = 95;        // img1/*.jpg quality
  bool write_depth = false;     // depth/NNNNNN.png (uint16, millimetres)
  bool write_ids = false;       // ids/NNNNNN.png (uint16 person id per pixel)
};

/// A whole scenario.
struct ScenarioSpec {
  std::string name;  // [a-z0-9_-]+, used in sequence names "<name>-<camera>"
  std::string description;
  std::string source;       // file it came from ("<default>" for the embedded default)
  std::string source_text;  // the YAML text it was parsed from
  std::string scene;
  scenes::SceneOptions scene_options;
  int frames = 150;
  double fps = 30;
  uint64_t seed = 1;
  std::vector<uint64_t> train_seeds, test_seeds;  // the suite's disjoint seed sets
  std::string robot_urdf = "default";  // "default" or a path (relative to the scenario file)
  robot::RobotModel robot;             // loaded, with render.width/height applied
  robot::BaseMotionSpec motion;
  std::vector<std::string> cameras;  // robot camera names to render
  sim::CrowdSpec crowd;
  sim::RenderQuality quality;
  OutputOptions output;
  sim::LightingScheduleSpec lighting;                  // `lighting:` (default: normal, no events)
  std::optional<sim::CameraModelConfig> camera_model;  // `camera_model:`; absent: clean renders
  std::vector<TrackerExpectation> expectations;        // `expectations:` (full tier), see regress/
  std::map<std::string, TierSpec> tiers;               // `tiers:` by name ("short")
};

}  // namespace ldt::scenarios
