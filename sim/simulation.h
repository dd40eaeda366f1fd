#pragma once
// One simulation run: the fixed per-frame step order of the test bed.
//
//   frame k (k = 1, 2, ...) shows simulated time t = (k - 1) / fps; never wall-clock time.
//   per step: 1. the crowd model advances every agent by dt = 1 / fps
//             2. the humanoid animator writes each person's qpos
//             3. the robot's base pose (a pure function of t) is written to its mocap body
//             4. the lighting schedule gives each light's scale at t
//             5. mj_kinematics + mj_camlight place bodies, geoms, cameras and lights
//   then, on request, each camera renders (RGB, depth, ids), ground truth is read off the clean
//   render, and the camera model (when set) turns the clean image into what the sensor delivers;
//   each person's image appearance (luminance, background, contrast, noise) is then measured on
//   that delivered image over the person's pixels of the id render.
//
//   Auto-exposure in a run is driven by the known lighting level, not by the rendered pixels, so
//   its state is a function of the frame number alone: AdvanceTo steps it without rendering, and a
//   resumed run that skips frames produces the same images as a full run.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/base_motion.h"
#include "sim/camera_model/camera_model.h"
#include "sim/crowd/crowd_model.h"
#include "sim/ground_truth/ground_truth.h"
#include "sim/render/renderer.h"
#include "sim/world/world_builder.h"

namespace ldt::sim {

/// Scale of a light with `role` ("ceiling", "window", "lamp") at time t (s); 1 = as designed.
using LightingFunction = std::function<double(const std::string& role, double t)>;

/// The overall lighting level of the scene at time t (s), in [0, 1]: what ground truth records.
using SceneLevelFunction = std::function<double(double t)>;

/// A camera of a frame: images and ground truth.
struct CameraFrame {
  std::string camera;  // robot camera name
  CameraView view;
  CameraImages images;
  std::vector<PersonTruth> people;
};

class Simulation {
 public:
  /// Builds the world and binds the run's dynamic parts. `cameras` are robot camera names.
  Simulation(const WorldSpec& world, robot::BaseMotionSpec motion,
             std::unique_ptr<CrowdModel> crowd, double fps, std::vector<std::string> cameras,
             LightingFunction lighting);

  /// Advances to frame `frame` (>= the current frame; the first frame is 1).
  void AdvanceTo(int frame);

  /// Renders every selected camera at the current frame and computes its ground truth.
  std::vector<CameraFrame> RenderCameras(bool want_ids = true);

  /// Takes the frame's recorded lighting level from `level` (default: the ceiling lights' scale).
  void SetSceneLevel(SceneLevelFunction level);

  /// Applies the camera model `config` to every rendered image from now on (one model per camera,
  /// noise seeded by camera index and frame). Its auto-exposure follows the scene level: the scene
  /// as designed (level 1) is exposed at gain 1 and the target gain is 1 / level, clamped to
  /// [min_gain, max_gain], reached with the configured lag. Call before the first AdvanceTo.
  void SetCameraModel(const CameraModelConfig& config);

  /// Current auto-exposure gain of the camera model (1 without one).
  double exposure_gain() const { return exposure_gain_; }

  int frame() const { return frame_; }
  double time_s() const { return (frame_ - 1) / fps_; }
  double fps() const { return fps_; }
  /// The frame's overall lighting level (SetSceneLevel; else the ceiling lights' scale).
  double lighting_level() const;
  const World& world() const { return world_; }
  const std::vector<AgentState>& agents() const { return crowd_->Agents(); }
  const robot::RobotModel& robot() const { return robot_; }
  const std::vector<std::string>& cameras() const { return cameras_; }
  robot::BasePose2D base_pose() const { return robot::BasePoseAt(motion_, time_s()); }

 private:
  void ApplyState();
  // exposure gain target for the scene level at time t
  double ExposureTarget(double t) const;
  // the image motion of camera `c` caused by the robot's motion at the current time
  ImageMotion CameraImageMotion(const CameraView& view) const;

  World world_;
  robot::RobotModel robot_;
  robot::BaseMotionSpec motion_;
  std::unique_ptr<CrowdModel> crowd_;
  double fps_;
  std::vector<std::string> cameras_;
  std::vector<int> camera_ids_;
  LightingFunction lighting_;
  SceneLevelFunction scene_level_;
  std::optional<CameraModelConfig> camera_model_;
  double exposure_gain_ = 1.0;
  std::unique_ptr<Renderer> renderer_;
  int frame_ = 1;
};

}  // namespace ldt::sim
