#pragma once
// SORT's constant-velocity Kalman filter (Bewley et al. 2016) on the state
// (u, v, s, r, du, dv, ds): box centre u, v in px, area s in px^2, aspect ratio r = w / h, and the
// per-frame rates of u, v, s (r is constant). Noise settings are sort.py's (filterpy):
// R = diag(1, 1, 10, 10), P0 = diag(10, 10, 10, 10, 1e4, 1e4, 1e4), Q = diag(1, 1, 1, 1, 1e-2,
// 1e-2, 1e-4).
#include <Eigen/Core>

#include "tracker/core/box.h"

namespace ldt::tracker {

using SortState = Eigen::Matrix<double, 7, 1>;  // (u, v, s, r, du, dv, ds)
using SortCovariance = Eigen::Matrix<double, 7, 7>;
using SortMeasurement = Eigen::Matrix<double, 4, 1>;  // (u, v, s, r)

/// (u, v, s, r) of a box: centre px, area px^2, width / height.
SortMeasurement BoxToSortMeasurement(const Box& box);
/// The box of a SORT state (width = sqrt(s r), height = s / width); NaN fields if s r < 0.
Box SortStateToBox(const SortState& x);

/// One box's filter: filterpy's KalmanFilter(dim_x=7, dim_z=4) with sort.py's matrices.
class SortKalmanFilter {
 public:
  /// Starts at the measured box with zero velocity and sort.py's initial covariance.
  explicit SortKalmanFilter(const Box& box);
  /// One frame ahead: x = F x, P = F P F^T + Q (sort.py first zeroes ds if s + ds <= 0).
  void Predict();
  /// Measurement update with filterpy's Joseph-form covariance update.
  void Update(const Box& box);
  const SortState& state() const { return x_; }
  const SortCovariance& covariance() const { return P_; }
  /// The box of the current state.
  Box box() const { return SortStateToBox(x_); }

 private:
  SortState x_;
  SortCovariance P_;
};

}  // namespace ldt::tracker
