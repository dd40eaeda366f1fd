#include "sim/ground_truth/camera_view.h"

namespace ldt::sim {

Eigen::Vector2d CameraView::Project(const Eigen::Vector3d& p_W, double* depth) const {
  const Eigen::Vector3d p_M = R_WM.transpose() * (p_W - position_W);
  const double z = -p_M.z();  // MuJoCo cameras look along their -z
  if (depth) *depth = z;
  return Eigen::Vector2d(cx + fx * p_M.x() / z, cy - fy * p_M.y() / z);
}

CameraView MakeCameraView(const mjModel* model, const mjData* data, int camera_id,
                          const robot::CameraSpec& spec) {
  (void)model;
  CameraView v;
  v.camera_id = camera_id;
  v.width = spec.width;
  v.height = spec.height;
  v.fx = spec.fx;
  v.fy = spec.fy;
  v.cx = spec.cx;
  v.cy = spec.cy;
  v.near = spec.near;
  v.position_W = Eigen::Map<const Eigen::Vector3d>(data->cam_xpos + 3 * camera_id);
  // cam_xmat is row-major
  v.R_WM = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->cam_xmat +
                                                                          9 * camera_id);
  return v;
}

}  // namespace ldt::sim
