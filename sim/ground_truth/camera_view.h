#pragma once
// A MuJoCo fixed camera as a pinhole: pose from mjData (after kinematics) and intrinsics from the
// robot's camera spec. Pixel convention as robot/camera_spec.h: (0,0) is the top-left corner of
// the top-left pixel, u right, v down.
#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "robot/camera_spec.h"

namespace ldt::sim {

struct CameraView {
  int camera_id = -1;                     // MuJoCo camera id
  int width = 0, height = 0;              // px
  double fx = 0, fy = 0, cx = 0, cy = 0;  // px
  double near = 0.05;                     // m
  Eigen::Vector3d position_W;             // camera centre in the world, m
  Eigen::Matrix3d R_WM;                   // MuJoCo camera axes (x right, y up, z back) in the world

  /// Pixel (u, v) of world point p_W and its depth along the viewing direction (m, > 0 in front).
  Eigen::Vector2d Project(const Eigen::Vector3d& p_W, double* depth) const;
};

/// The view of MuJoCo camera `camera_id` in the state `data`, with `spec`'s intrinsics.
CameraView MakeCameraView(const mjModel* model, const mjData* data, int camera_id,
                          const robot::CameraSpec& spec);

}  // namespace ldt::sim
