#include "robot/camera_spec.h"

#include <cmath>
#include <limits>

namespace ldt::robot {

Eigen::Matrix3d RotationCameraToOptical() {
  // x_O = right = -y_C, y_O = down = -z_C, z_O = forward = x_C
  Eigen::Matrix3d R_CO;
  R_CO << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return R_CO;
}

Eigen::Matrix3d RotationCameraToMujoco() {
  // x_M = right = -y_C, y_M = up = z_C, z_M = back = -x_C
  Eigen::Matrix3d R_CM;
  R_CM << 0, 0, -1, -1, 0, 0, 0, 1, 0;
  return R_CM;
}

Eigen::Isometry3d CameraSpec::X_BO() const {
  Eigen::Isometry3d X_CO = Eigen::Isometry3d::Identity();
  X_CO.linear() = RotationCameraToOptical();
  return X_BC * X_CO;
}

Eigen::Matrix3d CameraSpec::IntrinsicMatrix() const {
  Eigen::Matrix3d K;
  K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

void ComputeIntrinsics(CameraSpec* camera) {
  const double tan_half = std::tan(camera->hfov / 2.0);
  camera->fx = (camera->width / 2.0) / tan_half;
  camera->fy = camera->fx;
  camera->cx = camera->width / 2.0;
  camera->cy = camera->height / 2.0;
  const double fovy = 2.0 * std::atan(tan_half * camera->height / camera->width);
  camera->fovy_deg = fovy * 180.0 / M_PI;
}

Eigen::Vector2d ProjectToPixel(const CameraSpec& camera, const Eigen::Isometry3d& X_WC,
                               const Eigen::Vector3d& p_W, double* depth) {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  if (depth != nullptr) *depth = p_C.x();
  if (!(p_C.x() > 0.0)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return {camera.cx - camera.fx * p_C.y() / p_C.x(), camera.cy - camera.fy * p_C.z() / p_C.x()};
}

}  // namespace ldt::robot
