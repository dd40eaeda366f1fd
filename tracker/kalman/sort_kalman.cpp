#include "tracker/kalman/sort_kalman.h"

#include <Eigen/Dense>
#include <cmath>

namespace ldt::tracker {
namespace {

using Matrix47 = Eigen::Matrix<double, 4, 7>;
using Matrix74 = Eigen::Matrix<double, 7, 4>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;

SortCovariance TransitionMatrix() {
  SortCovariance F = SortCovariance::Identity();
  F(0, 4) = F(1, 5) = F(2, 6) = 1.0;
  return F;
}

Matrix47 MeasurementMatrix() {
  Matrix47 H = Matrix47::Zero();
  for (int i = 0; i < 4; ++i) H(i, i) = 1.0;
  return H;
}

SortCovariance ProcessNoise() {
  SortCovariance Q = SortCovariance::Identity();
  Q(4, 4) = Q(5, 5) = 0.01;
  Q(6, 6) = 0.01 * 0.01;
  return Q;
}

Matrix4 MeasurementNoise() {
  Matrix4 R = Matrix4::Identity();
  R(2, 2) = R(3, 3) = 10.0;
  return R;
}

}  // namespace

SortMeasurement BoxToSortMeasurement(const Box& box) {
  SortMeasurement z;
  z << box.left + box.width / 2.0, box.top + box.height / 2.0, box.width * box.height,
      box.width / box.height;
  return z;
}

Box SortStateToBox(const SortState& x) {
  const double w = std::sqrt(x(2) * x(3));
  const double h = x(2) / w;
  return Box{x(0) - w / 2.0, x(1) - h / 2.0, w, h};
}

SortKalmanFilter::SortKalmanFilter(const Box& box) {
  x_.setZero();
  x_.head<4>() = BoxToSortMeasurement(box);
  P_ = SortCovariance::Identity() * 10.0;
  P_.bottomRightCorner<3, 3>() *= 1000.0;
}

void SortKalmanFilter::Predict() {
  // sort.py: an area that would turn negative keeps its size instead
  if (x_(6) + x_(2) <= 0.0) x_(6) = 0.0;
  static const SortCovariance F = TransitionMatrix();
  static const SortCovariance Q = ProcessNoise();
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
}

void SortKalmanFilter::Update(const Box& box) {
  static const Matrix47 H = MeasurementMatrix();
  static const Matrix4 R = MeasurementNoise();
  const SortMeasurement y = BoxToSortMeasurement(box) - H * x_;
  const Matrix4 S = H * P_ * H.transpose() + R;
  const Matrix74 K = P_ * H.transpose() * S.inverse();
  x_ = x_ + K * y;
  // Joseph form, as filterpy: P = (I - KH) P (I - KH)^T + K R K^T
  const SortCovariance I_KH = SortCovariance::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
}

}  // namespace ldt::tracker
