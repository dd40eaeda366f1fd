#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "sim/world/mujoco_warnings.h"

namespace ldt::sim {

Simulation::Simulation(const WorldSpec& world, robot::BaseMotionSpec motion,
                       std::unique_ptr<CrowdModel> crowd, double fps,
                       std::vector<std::string> cameras, LightingFunction lighting)
    : world_(BuildWorld(world)),
      robot_(world.robot),
      motion_(std::move(motion)),
      crowd_(std::move(crowd)),
      fps_(fps),
      cameras_(std::move(cameras)),
      lighting_(std::move(lighting)) {
  LDT_CHECK(fps_ > 0, "fps must be positive");
  LDT_CHECK(crowd_ != nullptr, "no crowd model");
  const mjModel* m = world_.model.get();
  for (const auto& name : cameras_) {
    robot_.Camera(name);  // throws InputError listing the robot's cameras
    const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
    LDT_CHECK(id >= 0, "camera " << name << " missing from the compiled world");
    camera_ids_.push_back(id);
    const robot::CameraSpec& spec = robot_.Camera(name);
    if (spec.width != world_.max_width || spec.height != world_.max_height)
      throw InputError("cameras: all rendered cameras must share one image size; '" + name +
                       "' is " + std::to_string(spec.width) + "x" + std::to_string(spec.height));
  }
  renderer_ = std::make_unique<Renderer>(m, world_.max_width, world_.max_height, world.quality);
  ApplyState();
}

void Simulation::AdvanceTo(int frame) {
  LDT_CHECK(frame >= frame_, "cannot go back from frame " << frame_ << " to " << frame);
  const double dt = 1.0 / fps_;
  while (frame_ < frame) {
    // 1. crowd (sees the robot where it was at the start of the step)
    const robot::BasePose2D pose = robot::BasePoseAt(motion_, time_s());
    const robot::BaseVelocity2D vel = robot::BaseVelocityAt(motion_, time_s());
    RobotFloorState robot_state;
    robot_state.x = pose.x;
    robot_state.y = pose.y;
    robot_state.yaw = pose.yaw;
    robot_state.vx = vel.linear_W.x();
    robot_state.vy = vel.linear_W.y();
    crowd_->Step(dt, robot_state);
    ++frame_;
    // auto-exposure: log(gain) follows log(target) with a first-order lag, no pixels needed
    if (camera_model_ && camera_model_->auto_exposure.enabled) {
      const double alpha = 1 - std::exp(-dt / camera_model_->auto_exposure.time_constant);
      exposure_gain_ =
          std::exp(std::log(exposure_gain_) +
                   alpha * (std::log(ExposureTarget(time_s())) - std::log(exposure_gain_)));
    }
  }
  ApplyState();
}

void Simulation::ApplyState() {
  const mjModel* m = world_.model.get();
  mjData* d = world_.data.get();
  const double t = time_s();
  // 2. people
  const auto& agents = crowd_->Agents();
  for (const PersonBinding& person : world_.people) {
    for (const AgentState& a : agents) {
      if (a.id == person.id) {
        person.rig->Apply(a, t, d);
        break;
      }
    }
  }
  // 3. robot base
  const robot::BasePose2D pose = robot::BasePoseAt(motion_, t);
  mjtNum* pos = d->mocap_pos + 3 * world_.robot_mocap;
  mjtNum* quat = d->mocap_quat + 4 * world_.robot_mocap;
  pos[0] = pose.x;
  pos[1] = pose.y;
  pos[2] = 0;
  quat[0] = std::cos(0.5 * pose.yaw);
  quat[1] = quat[2] = 0;
  quat[3] = std::sin(0.5 * pose.yaw);
  // 5. kinematics (4. lighting is applied per render from the schedule)
  mj_kinematics(m, d);
  mj_camlight(m, d);
  ThrowIfMujocoWarned("frame " + std::to_string(frame_) + ": kinematics");
}

double Simulation::lighting_level() const {
  if (scene_level_) return scene_level_(time_s());
  return lighting_ ? lighting_("ceiling", time_s()) : 1.0;
}

void Simulation::SetSceneLevel(SceneLevelFunction level) {
  scene_level_ = std::move(level);
}

void Simulation::SetCameraModel(const CameraModelConfig& config) {
  LDT_CHECK(frame_ == 1, "set the camera model before advancing the simulation");
  config.Validate();
  camera_model_ = config;
  const auto& ae = config.auto_exposure;
  exposure_gain_ = !ae.enabled          ? ae.fixed_gain
                   : ae.start_converged ? ExposureTarget(time_s())
                                        : 1.0;
}

double Simulation::ExposureTarget(double t) const {
  const auto& ae = camera_model_->auto_exposure;
  const double level = scene_level_ ? scene_level_(t) : lighting_ ? lighting_("ceiling", t) : 1.0;
  return std::clamp(1.0 / std::max(level, 1e-3), ae.min_gain, ae.max_gain);
}

ImageMotion Simulation::CameraImageMotion(const CameraView& view) const {
  const robot::BaseVelocity2D vel = robot::BaseVelocityAt(motion_, time_s());
  const robot::BasePose2D pose = robot::BasePoseAt(motion_, time_s());
  // camera velocity in the world: base velocity plus the yaw rate's lever arm
  const double rx = view.position_W.x() - pose.x, ry = view.position_W.y() - pose.y;
  const Eigen::Vector3d v_W(vel.linear_W.x() - vel.yaw_rate * ry,
                            vel.linear_W.y() + vel.yaw_rate * rx, 0.0);
  const Eigen::Vector3d w_W(0, 0, vel.yaw_rate);
  // optical frame (x right, y down, z forward) from MuJoCo's camera axes (x right, y up, z back)
  Eigen::Matrix3d R_WO;
  R_WO.col(0) = view.R_WM.col(0);
  R_WO.col(1) = -view.R_WM.col(1);
  R_WO.col(2) = -view.R_WM.col(2);
  const Eigen::Vector3d v_O = R_WO.transpose() * v_W, w_O = R_WO.transpose() * w_W;
  const double w[3] = {w_O.x(), w_O.y(), w_O.z()}, v[3] = {v_O.x(), v_O.y(), v_O.z()};
  constexpr double kTypicalDepth = 3.0;  // m, indoor scenes
  return ImageMotionFromCameraMotion(w, v, view.fx, view.fy, kTypicalDepth);
}

std::vector<CameraFrame> Simulation::RenderCameras(bool want_ids) {
  const mjModel* m = world_.model.get();
  mjData* d = world_.data.get();
  std::vector<float> light_scale(world_.light_roles.size(), 1.0f);
  if (lighting_) {
    for (size_t i = 0; i < light_scale.size(); ++i)
      light_scale[i] = static_cast<float>(lighting_(world_.light_roles[i], time_s()));
  }
  std::vector<CameraFrame> frames;
  for (size_t c = 0; c < cameras_.size(); ++c) {
    CameraFrame f;
    f.camera = cameras_[c];
    const robot::CameraSpec& spec = robot_.Camera(cameras_[c]);
    f.view = MakeCameraView(m, d, camera_ids_[c], spec);
    renderer_->Render(m, d, camera_ids_[c], light_scale, want_ids, &f.images);
    f.people = ComputeGroundTruth(m, d, world_, f.view, f.images, agents());
    // sensor effects on the image only: ground truth above comes from the clean render
    if (camera_model_) {
      CameraModelConfig config = *camera_model_;
      config.auto_exposure.enabled = false;
      config.auto_exposure.fixed_gain = exposure_gain_;
      CameraModel sensor(config, static_cast<int>(c));
      f.images.bgr = sensor.Apply(f.images.bgr, frame_, 1.0 / fps_, CameraImageMotion(f.view));
    }
    // what the delivered image shows of each person (exposure, noise, blur, JPEG included)
    MeasurePeopleInImage(world_, f.images.bgr, f.images.geom_id, &f.people);
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace ldt::sim
