#pragma once
// DeepSORT's and ByteTrack's constant-velocity Kalman filter (Wojke et al. 2017) on the state
// (x, y, a, h, vx, vy, va, vh): box centre x, y in px, aspect ratio a = w / h, height h in px and
// their per-frame velocities. Noise scales with the height: std weights 1/20 (position) and 1/160
// (velocity), as deep_sort/kalman_filter.py.
#include <Eigen/Core>
#include <vector>

#include "tracker/core/box.h"

namespace ldt::tracker {

using XyahMean = Eigen::Matrix<double, 8, 1>;  // (x, y, a, h, vx, vy, va, vh)
using XyahCovariance = Eigen::Matrix<double, 8, 8>;
using XyahMeasurement = Eigen::Matrix<double, 4, 1>;  // (x, y, a, h)
using XyahMeasurementCovariance = Eigen::Matrix<double, 4, 4>;

/// (x, y, a, h) of a box: centre px, width / height, height px.
XyahMeasurement BoxToXyah(const Box& box);
/// The box whose (x, y, a, h) are the first four entries of `mean`.
Box XyahToBox(const XyahMean& mean);

/// Gaussian state of one track (mean and covariance); the filter itself holds no state.
struct XyahGaussian {
  XyahMean mean;
  XyahCovariance covariance;
};

/// Pure maths of the 8-D filter (deep_sort's KalmanFilter class, same constants).
class XyahKalmanFilter {
 public:
  static constexpr double kStdWeightPosition = 1.0 / 20.0;
  static constexpr double kStdWeightVelocity = 1.0 / 160.0;

  /// A new track at a measurement: zero velocity, std (2 wp h, 2 wp h, 1e-2, 2 wp h,
  /// 10 wv h, 10 wv h, 1e-5, 10 wv h).
  XyahGaussian Initiate(const XyahMeasurement& z) const;
  /// One frame ahead with motion noise std (wp h, wp h, 1e-2, wp h, wv h, wv h, 1e-5, wv h).
  XyahGaussian Predict(const XyahGaussian& g) const;
  /// Projection to measurement space, adding std (wp h, wp h, 1e-1, wp h) of measurement noise.
  void Project(const XyahGaussian& g, XyahMeasurement* mean, XyahMeasurementCovariance* cov) const;
  /// Measurement update (Cholesky solve for the gain, as deep_sort).
  XyahGaussian Update(const XyahGaussian& g, const XyahMeasurement& z) const;
  /// Squared Mahalanobis distance of each measurement to the projected state; with
  /// only_position, over (x, y) only (compare with ChiSquare95(2), else ChiSquare95(4)).
  std::vector<double> GatingDistance(const XyahGaussian& g,
                                     const std::vector<XyahMeasurement>& measurements,
                                     bool only_position = false) const;
};

}  // namespace ldt::tracker
