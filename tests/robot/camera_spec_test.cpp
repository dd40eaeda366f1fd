#include "robot/camera_spec.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot/base_motion.h"
#include "robot/robot_model.h"

namespace ldt::robot {
namespace {

TEST(CameraSpecTest, IntrinsicsFromSizeAndFov) {
  CameraSpec camera;
  camera.width = 640;
  camera.height = 480;
  camera.hfov = M_PI / 2.0;
  ComputeIntrinsics(&camera);
  EXPECT_NEAR(camera.fx, 320.0, 1e-9);
  EXPECT_NEAR(camera.fy, 320.0, 1e-9);
  EXPECT_DOUBLE_EQ(camera.cx, 320.0);
  EXPECT_DOUBLE_EQ(camera.cy, 240.0);
  EXPECT_NEAR(camera.fovy_deg, 2.0 * std::atan(0.75) * 180.0 / M_PI, 1e-12);
  camera.hfov = M_PI / 3.0;
  camera.width = 1280;
  camera.height = 720;
  ComputeIntrinsics(&camera);
  EXPECT_NEAR(camera.fx, 640.0 / std::tan(M_PI / 6.0), 1e-9);
  EXPECT_NEAR(camera.fovy_deg,
              2.0 * std::atan(std::tan(M_PI / 6.0) * 720.0 / 1280.0) * 180.0 / M_PI, 1e-12);
}

TEST(CameraSpecTest, PointAheadLandsOnThePrincipalPoint) {
  const RobotModel robot = LoadDefaultRobotModel();
  const CameraSpec& front = robot.Camera("front");
  const Eigen::Isometry3d X_WB = BasePoseToIsometry({1.0, 2.0, 0.3});
  const Eigen::Isometry3d X_WC = X_WB * front.X_BC;
  const Eigen::Vector3d ahead = X_WC * Eigen::Vector3d(2.0, 0.0, 0.0);
  double depth = 0.0;
  const Eigen::Vector2d uv = ProjectToPixel(front, X_WC, ahead, &depth);
  EXPECT_NEAR(uv.x(), front.cx, 1e-9);
  EXPECT_NEAR(uv.y(), front.cy, 1e-9);
  EXPECT_NEAR(depth, 2.0, 1e-12);
}

TEST(CameraSpecTest, PointLeftAndUpMovesLeftAndUpInTheImage) {
  const RobotModel robot = LoadDefaultRobotModel();
  const CameraSpec& front = robot.Camera("front");
  const Eigen::Isometry3d X_WC = front.X_BC;
  // 1 m left of the optical axis at 2 m: u = cx - fx/2
  double depth = 0.0;
  Eigen::Vector2d uv = ProjectToPixel(front, X_WC, X_WC * Eigen::Vector3d(2.0, 1.0, 0.0), &depth);
  EXPECT_NEAR(uv.x(), front.cx - front.fx / 2.0, 1e-9);
  EXPECT_NEAR(uv.y(), front.cy, 1e-9);
  EXPECT_NEAR(uv.x(), 160.0, 1e-9);
  // 0.5 m up at 2 m: v = cy - fy/4
  uv = ProjectToPixel(front, X_WC, X_WC * Eigen::Vector3d(2.0, 0.0, 0.5), nullptr);
  EXPECT_NEAR(uv.y(), front.cy - front.fy / 4.0, 1e-9);
  // the same point through the optical frame and K
  const Eigen::Vector3d p_W = X_WC * Eigen::Vector3d(3.0, -0.4, 0.7);
  const Eigen::Vector3d p_O = front.X_BO().inverse() * p_W;
  const Eigen::Vector3d h = front.IntrinsicMatrix() * p_O;
  uv = ProjectToPixel(front, X_WC, p_W, nullptr);
  EXPECT_NEAR(uv.x(), h.x() / h.z(), 1e-9);
  EXPECT_NEAR(uv.y(), h.y() / h.z(), 1e-9);
}

TEST(CameraSpecTest, PointBehindIsNotInFront) {
  const RobotModel robot = LoadDefaultRobotModel();
  const CameraSpec& left = robot.Camera("left");
  const Eigen::Isometry3d X_WC = left.X_BC;
  double depth = 0.0;
  const Eigen::Vector2d uv =
      ProjectToPixel(left, X_WC, X_WC * Eigen::Vector3d(-1.0, 0.0, 0.0), &depth);
  EXPECT_NEAR(depth, -1.0, 1e-12);
  EXPECT_TRUE(std::isnan(uv.x()));
  EXPECT_TRUE(std::isnan(uv.y()));
  // a point 2 m to the robot's left is straight ahead of the left camera
  const Eigen::Vector2d centre =
      ProjectToPixel(left, X_WC, Eigen::Vector3d(0.0, 2.11, 1.2), &depth);
  EXPECT_NEAR(depth, 2.0, 1e-9);
  EXPECT_NEAR(centre.x(), 320.0, 1e-9);
  EXPECT_NEAR(centre.y(), 240.0, 1e-9);
}

}  // namespace
}  // namespace ldt::robot
