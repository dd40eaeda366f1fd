#pragma once
// One robot camera: image size, field of view, clip range, rate, pose on the robot and pinhole
// intrinsics, plus the projection of world points to pixels.
//
// Camera conventions (the same as robot/urdf/service_robot.urdf documents):
//   camera link frame C (REP-103): x forward (viewing direction, depth), y left, z up. X_BC and
//     the X_WC passed to ProjectToPixel are poses of this frame.
//   optical frame O: z forward, x right, y down (urdfdom's sensor <origin>, REP-103 "_optical").
//   MuJoCo camera frame M: looks along its -z with +y up (x_M = right, y_M = up, z_M = back).
//   pixels: u right, v down, continuous coordinates with (0, 0) at the top-left corner of the
//     top-left pixel, so pixel (i, j) covers [i, i+1) x [j, j+1) and its centre is (i+0.5, j+0.5);
//     the principal point (cx, cy) = (w/2, h/2) is the image centre, as in OpenGL/MuJoCo renders.
#include <string>

#include <Eigen/Geometry>

namespace ldt::robot {

/// Rotation of the optical frame O in the camera link frame C (columns: x_O, y_O, z_O in C).
Eigen::Matrix3d RotationCameraToOptical();

/// Rotation of the MuJoCo camera frame M in the camera link frame C (columns: x_M, y_M, z_M in C).
Eigen::Matrix3d RotationCameraToMujoco();

/// A camera of the robot, as loaded from a urdfdom <sensor> element.
struct CameraSpec {
  std::string name;  ///< sensor name ("front", "left", "back", "right" on the default robot)
  std::string link;  ///< the link the sensor is attached to (parent_link_name)
  int width = 640;   ///< image width (px)
  int height = 480;  ///< image height (px)
  double hfov = 1.5707963267948966;  ///< horizontal field of view (rad), in (0, pi)
  double near = 0.05;                ///< near clip distance (m)
  double far = 30.0;                 ///< far clip distance (m)
  double rate_hz = 30.0;             ///< frame rate (Hz)
  /// Pose of the camera frame C (REP-103: x forward) in the robot base frame B (the root link),
  /// composed through the kinematic tree with every joint at zero.
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  /// Pose of the camera frame C in its link frame L (from the sensor <origin>).
  Eigen::Isometry3d X_LC = Eigen::Isometry3d::Identity();
  double fx = 320.0;                    ///< focal length along u (px)
  double fy = 320.0;                    ///< focal length along v (px), equal to fx (square pixels)
  double cx = 320.0;                    ///< principal point u (px) = width / 2
  double cy = 240.0;                    ///< principal point v (px) = height / 2
  double fovy_deg = 73.73979529168804;  ///< vertical field of view (deg), MuJoCo's camera fovy

  /// Pose of the optical frame O (z forward, x right, y down) in the base frame.
  Eigen::Isometry3d X_BO() const;
  /// The 3x3 pinhole matrix K that maps optical-frame points to homogeneous pixels.
  Eigen::Matrix3d IntrinsicMatrix() const;
};

/// Fills fx, fy, cx, cy and fovy_deg from width, height and hfov: fx = fy = (w/2)/tan(hfov/2),
/// cx = w/2, cy = h/2, fovy = 2 atan(tan(hfov/2) h / w) in degrees.
void ComputeIntrinsics(CameraSpec* camera);

/// Projects the world point p_W (m) into the camera whose frame C is at X_WC in the world.
/// Returns the pixel (u, v) = (cx - fx y/x, cy - fy z/x) with (x, y, z) = p_C; writes the depth
/// x (m along the camera's forward axis) to *depth when depth is not null. The point is in front
/// of the camera iff the depth is > 0; for depth <= 0 the returned pixel is (NaN, NaN).
Eigen::Vector2d ProjectToPixel(const CameraSpec& camera, const Eigen::Isometry3d& X_WC,
                               const Eigen::Vector3d& p_W, double* depth);

}  // namespace ldt::robot
