#include "tracker/kalman/xyah_kalman.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

namespace ldt::tracker {
namespace {

using Matrix48 = Eigen::Matrix<double, 4, 8>;

XyahCovariance MotionMatrix() {
  XyahCovariance F = XyahCovariance::Identity();
  for (int i = 0; i < 4; ++i) F(i, 4 + i) = 1.0;  // dt = 1 frame
  return F;
}

Matrix48 UpdateMatrix() {
  Matrix48 H = Matrix48::Zero();
  for (int i = 0; i < 4; ++i) H(i, i) = 1.0;
  return H;
}

}  // namespace

XyahMeasurement BoxToXyah(const Box& box) {
  XyahMeasurement z;
  z << box.left + box.width / 2.0, box.top + box.height / 2.0, box.width / box.height, box.height;
  return z;
}

Box XyahToBox(const XyahMean& mean) {
  const double h = mean(3);
  const double w = mean(2) * h;
  return Box{mean(0) - w / 2.0, mean(1) - h / 2.0, w, h};
}

XyahGaussian XyahKalmanFilter::Initiate(const XyahMeasurement& z) const {
  XyahGaussian g;
  g.mean << z, 0.0, 0.0, 0.0, 0.0;
  const double h = z(3);
  Eigen::Matrix<double, 8, 1> std;
  std << 2 * kStdWeightPosition * h, 2 * kStdWeightPosition * h, 1e-2, 2 * kStdWeightPosition * h,
      10 * kStdWeightVelocity * h, 10 * kStdWeightVelocity * h, 1e-5, 10 * kStdWeightVelocity * h;
  g.covariance = std.array().square().matrix().asDiagonal();
  return g;
}

XyahGaussian XyahKalmanFilter::Predict(const XyahGaussian& g) const {
  static const XyahCovariance F = MotionMatrix();
  const double h = g.mean(3);
  Eigen::Matrix<double, 8, 1> std;
  std << kStdWeightPosition * h, kStdWeightPosition * h, 1e-2, kStdWeightPosition * h,
      kStdWeightVelocity * h, kStdWeightVelocity * h, 1e-5, kStdWeightVelocity * h;
  XyahGaussian out;
  out.mean = F * g.mean;
  out.covariance = F * g.covariance * F.transpose();
  out.covariance.diagonal() += std.array().square().matrix();
  return out;
}

void XyahKalmanFilter::Project(const XyahGaussian& g, XyahMeasurement* mean,
                               XyahMeasurementCovariance* cov) const {
  const double h = g.mean(3);
  XyahMeasurement std;
  std << kStdWeightPosition * h, kStdWeightPosition * h, 1e-1, kStdWeightPosition * h;
  *mean = g.mean.head<4>();
  *cov = g.covariance.topLeftCorner<4, 4>();
  cov->diagonal() += std.array().square().matrix();
}

XyahGaussian XyahKalmanFilter::Update(const XyahGaussian& g, const XyahMeasurement& z) const {
  static const Matrix48 H = UpdateMatrix();
  XyahMeasurement projected_mean;
  XyahMeasurementCovariance projected_cov;
  Project(g, &projected_mean, &projected_cov);
  // K = P H^T S^-1, solved with the Cholesky factor of S as deep_sort's cho_solve
  const Eigen::LLT<XyahMeasurementCovariance> llt(projected_cov);
  const Eigen::Matrix<double, 8, 4> PHt = g.covariance * H.transpose();
  const Eigen::Matrix<double, 8, 4> K = llt.solve(PHt.transpose()).transpose();
  XyahGaussian out;
  out.mean = g.mean + K * (z - projected_mean);
  out.covariance = g.covariance - K * projected_cov * K.transpose();
  return out;
}

std::vector<double> XyahKalmanFilter::GatingDistance(
    const XyahGaussian& g, const std::vector<XyahMeasurement>& measurements,
    bool only_position) const {
  XyahMeasurement mean;
  XyahMeasurementCovariance cov;
  Project(g, &mean, &cov);
  std::vector<double> out;
  out.reserve(measurements.size());
  if (only_position) {
    const Eigen::Matrix2d L = cov.topLeftCorner<2, 2>().llt().matrixL();
    for (const XyahMeasurement& m : measurements) {
      const Eigen::Vector2d d = m.head<2>() - mean.head<2>();
      out.push_back(L.triangularView<Eigen::Lower>().solve(d).squaredNorm());
    }
    return out;
  }
  const XyahMeasurementCovariance L = cov.llt().matrixL();
  for (const XyahMeasurement& m : measurements) {
    const XyahMeasurement d = m - mean;
    out.push_back(L.triangularView<Eigen::Lower>().solve(d).squaredNorm());
  }
  return out;
}

}  // namespace ldt::tracker
