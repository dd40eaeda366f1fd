#include <gtest/gtest.h>

#include "tracker/kalman/chi_square.h"
#include "tracker/kalman/sort_kalman.h"
#include "tracker/kalman/xyah_kalman.h"

using namespace ldt::tracker;

// SORT filter, one predict and one update, by hand.
// Box (10, 20, 20, 40): u = 20, v = 40, s = 800, r = 0.5. P0 = diag(10,10,10,10, 1e4,1e4,1e4).
// Predict (zero velocity): x unchanged. P = F P F^T + Q, per (pos, rate) pair:
//   P_uu = 10 + 1e4 + 1 = 10011, P_u,du = 1e4, P_du,du = 1e4 + 0.01 = 10000.01;
//   P_ss = 10011, P_ds,ds = 1e4 + 1e-4; P_rr = 10 + 1 = 11 (r has no rate).
// Update with box (12, 20, 20, 40): z = (22, 40, 800, 0.5), innovation (2, 0, 0, 0).
//   S_u = P_uu + R_u = 10012; K_u = 10011 / 10012, K_du = 1e4 / 10012.
//   u = 20 + 2 * 10011 / 10012 = 21.99980024; du = 2e4 / 10012 = 1.997602877.
//   P_uu' = 10011 - 10011^2 / 10012 = 10011 / 10012 = 0.9999001198;
//   P_du,du' = 10000.01 - 1e8 / 10012 = 11.99561726.
//   s: S_s = 10011 + 10 = 10021, innovation 0 -> s stays 800; P_ss' = 10011 * 10 / 10021
//   = 9.990020956.
TEST(SortKalman, OnePredictOneUpdateByHand) {
  SortKalmanFilter kf(Box{10, 20, 20, 40});
  kf.Predict();
  EXPECT_DOUBLE_EQ(kf.state()(0), 20.0);
  EXPECT_DOUBLE_EQ(kf.state()(2), 800.0);
  EXPECT_NEAR(kf.covariance()(0, 0), 10011.0, 1e-9);
  EXPECT_NEAR(kf.covariance()(0, 4), 10000.0, 1e-9);
  EXPECT_NEAR(kf.covariance()(4, 4), 10000.01, 1e-9);
  EXPECT_NEAR(kf.covariance()(6, 6), 10000.0001, 1e-9);
  EXPECT_NEAR(kf.covariance()(3, 3), 11.0, 1e-12);
  kf.Update(Box{12, 20, 20, 40});
  EXPECT_NEAR(kf.state()(0), 21.99980024, 1e-8);
  EXPECT_NEAR(kf.state()(4), 1.997602877, 1e-8);
  EXPECT_NEAR(kf.state()(1), 40.0, 1e-12);
  EXPECT_NEAR(kf.state()(2), 800.0, 1e-9);
  EXPECT_NEAR(kf.covariance()(0, 0), 0.9999001198, 1e-8);
  EXPECT_NEAR(kf.covariance()(4, 4), 11.99561726, 1e-6);
  EXPECT_NEAR(kf.covariance()(2, 2), 9.990020956, 1e-8);
  const Box b = kf.box();
  EXPECT_NEAR(b.width, 20.0, 1e-9);
  EXPECT_NEAR(b.height, 40.0, 1e-9);
  EXPECT_NEAR(b.left, 11.99980024, 1e-8);
}

TEST(SortKalman, BoxConversionRoundTrip) {
  const Box in{3, 4, 30, 60};
  const SortMeasurement z = BoxToSortMeasurement(in);
  EXPECT_DOUBLE_EQ(z(0), 18.0);
  EXPECT_DOUBLE_EQ(z(1), 34.0);
  EXPECT_DOUBLE_EQ(z(2), 1800.0);
  EXPECT_DOUBLE_EQ(z(3), 0.5);
  SortState x = SortState::Zero();
  x.head<4>() = z;
  const Box out = SortStateToBox(x);
  EXPECT_NEAR(out.left, 3.0, 1e-12);
  EXPECT_NEAR(out.height, 60.0, 1e-12);
}

// DeepSORT / ByteTrack filter, by hand. z = (20, 40, 0.5, 40), h = 40, wp = 1/20, wv = 1/160.
// Initiate: std (4, 4, 1e-2, 4, 2.5, 2.5, 1e-5, 2.5) -> variances (16, 16, 1e-4, 16, 6.25, ...).
// Predict: motion std (2, 2, 1e-2, 2, 0.25, 0.25, 1e-5, 0.25):
//   P_xx = 16 + 6.25 + 4 = 26.25, P_x,vx = 6.25, P_vx,vx = 6.25 + 0.0625 = 6.3125;
//   P_aa = 1e-4 + 1e-10 + 1e-4.
// Gating of (22, 40, 0.5, 40): projected S_xx = 26.25 + 2^2 = 30.25; d^2 = 2^2 / 30.25 = 0.1322314.
// Update with it: K_x = 26.25 / 30.25 = 0.8677685950, K_vx = 6.25 / 30.25 = 0.2066115702;
//   x = 20 + 2 K_x = 21.73553719, vx = 2 K_vx = 0.4132231405;
//   P_xx' = 26.25 * 4 / 30.25 = 3.471074380, P_vx,vx' = 6.3125 - 6.25^2 / 30.25 = 5.021177686.
TEST(XyahKalman, InitiatePredictGateUpdateByHand) {
  const XyahKalmanFilter kf;
  const XyahMeasurement z = BoxToXyah(Box{10, 20, 20, 40});
  EXPECT_DOUBLE_EQ(z(0), 20.0);
  EXPECT_DOUBLE_EQ(z(2), 0.5);
  XyahGaussian g = kf.Initiate(z);
  EXPECT_NEAR(g.covariance(0, 0), 16.0, 1e-12);
  EXPECT_NEAR(g.covariance(2, 2), 1e-4, 1e-15);
  EXPECT_NEAR(g.covariance(4, 4), 6.25, 1e-12);
  EXPECT_NEAR(g.covariance(6, 6), 1e-10, 1e-20);
  g = kf.Predict(g);
  EXPECT_NEAR(g.covariance(0, 0), 26.25, 1e-12);
  EXPECT_NEAR(g.covariance(0, 4), 6.25, 1e-12);
  EXPECT_NEAR(g.covariance(4, 4), 6.3125, 1e-12);
  EXPECT_NEAR(g.covariance(3, 3), 26.25, 1e-12);
  EXPECT_NEAR(g.covariance(2, 2), 2e-4 + 1e-10, 1e-15);

  XyahMeasurement m;
  m << 22, 40, 0.5, 40;
  const std::vector<double> d = kf.GatingDistance(g, {m, z});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0], 4.0 / 30.25, 1e-9);
  EXPECT_NEAR(d[1], 0.0, 1e-12);
  EXPECT_NEAR(kf.GatingDistance(g, {m}, true)[0], 4.0 / 30.25, 1e-9);

  g = kf.Update(g, m);
  EXPECT_NEAR(g.mean(0), 21.73553719, 1e-8);
  EXPECT_NEAR(g.mean(4), 0.4132231405, 1e-9);
  EXPECT_NEAR(g.mean(1), 40.0, 1e-12);
  EXPECT_NEAR(g.covariance(0, 0), 3.471074380, 1e-8);
  EXPECT_NEAR(g.covariance(4, 4), 5.021177686, 1e-8);
  const Box b = XyahToBox(g.mean);
  EXPECT_NEAR(b.width, 20.0, 1e-9);
  EXPECT_NEAR(b.height, 40.0, 1e-9);
}

TEST(ChiSquare, TableValuesAndRange) {
  EXPECT_DOUBLE_EQ(ChiSquare95(4), 9.4877);
  EXPECT_DOUBLE_EQ(ChiSquare95(2), 5.9915);
  EXPECT_THROW(ChiSquare95(10), ldt::InternalError);
}
