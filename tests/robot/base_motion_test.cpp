#include "robot/base_motion.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/error.h"

namespace ldt::robot {
namespace {

BaseMotionSpec Spec(const decltype(BaseMotionSpec::pattern)& pattern) {
  BaseMotionSpec spec;
  spec.pattern = pattern;
  return spec;
}

std::string ValidationError(const BaseMotionSpec& spec) {
  try {
    spec.ValidateOrThrow("robot.motion");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BaseMotionTest, StillStaysPut) {
  const BaseMotionSpec spec = Spec(StillMotion{{1.0, 2.0, 0.5}});
  const BasePose2D pose = BasePoseAt(spec, 12.0);
  EXPECT_DOUBLE_EQ(pose.x, 1.0);
  EXPECT_DOUBLE_EQ(pose.y, 2.0);
  EXPECT_DOUBLE_EQ(pose.yaw, 0.5);
  EXPECT_EQ(BaseVelocityAt(spec, 3.0).linear_W.norm(), 0.0);
  EXPECT_EQ(spec.PatternName(), "still");
}

TEST(BaseMotionTest, TranslationMovesAtItsVelocity) {
  TranslationMotion m;
  m.start = {1.0, 0.0, 0.3};
  m.velocity_mps = Eigen::Vector2d(0.5, -0.25);
  const BasePose2D pose = BasePoseAt(Spec(m), 4.0);
  EXPECT_NEAR(pose.x, 3.0, 1e-12);
  EXPECT_NEAR(pose.y, -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(pose.yaw, 0.3);
}

TEST(BaseMotionTest, TranslationBackAndForthTurnsAtTheEnds) {
  TranslationMotion m;
  m.velocity_mps = Eigen::Vector2d(0.0, 0.5);
  m.back_and_forth = true;
  m.distance_m = 2.0;  // 4 s per leg
  const BaseMotionSpec spec = Spec(m);
  EXPECT_NEAR(BasePoseAt(spec, 2.0).y, 1.0, 1e-12);
  EXPECT_NEAR(BasePoseAt(spec, 4.0).y, 2.0, 1e-12);
  EXPECT_NEAR(BasePoseAt(spec, 6.0).y, 1.0, 1e-12);
  EXPECT_NEAR(BasePoseAt(spec, 8.0).y, 0.0, 1e-12);
  EXPECT_NEAR(BasePoseAt(spec, 9.0).y, 0.5, 1e-12);
  EXPECT_NEAR(BaseVelocityAt(spec, 5.0).linear_W.y(), -0.5, 1e-12);
  EXPECT_NEAR(BaseVelocityAt(spec, 1.0).linear_W.y(), 0.5, 1e-12);
}

TEST(BaseMotionTest, RotationInPlaceTurnsContinuously) {
  const BaseMotionSpec spec = Spec(RotationInPlaceMotion{{2.0, 3.0, 0.0}, 0.5});
  const BasePose2D pose = BasePoseAt(spec, 10.0);
  EXPECT_DOUBLE_EQ(pose.x, 2.0);
  EXPECT_NEAR(pose.yaw, 5.0, 1e-12);  // not wrapped
  EXPECT_DOUBLE_EQ(BaseVelocityAt(spec, 1.0).yaw_rate, 0.5);
}

TEST(BaseMotionTest, ArcAfterAQuarterTurn) {
  ArcMotion m;
  m.centre = Eigen::Vector2d(1.0, 1.0);
  m.radius_m = 2.0;
  m.angular_speed_radps = 0.25;
  m.start_angle_rad = 0.0;
  const BaseMotionSpec spec = Spec(m);
  const BasePose2D start = BasePoseAt(spec, 0.0);
  EXPECT_NEAR(start.x, 3.0, 1e-12);
  EXPECT_NEAR(start.y, 1.0, 1e-12);
  EXPECT_NEAR(start.yaw, M_PI / 2.0, 1e-12);  // heading +y, counter-clockwise
  const double quarter = (M_PI / 2.0) / 0.25;
  const BasePose2D pose = BasePoseAt(spec, quarter);
  EXPECT_NEAR(pose.x, 1.0, 1e-12);
  EXPECT_NEAR(pose.y, 3.0, 1e-12);
  EXPECT_NEAR(pose.yaw, M_PI, 1e-12);
  const BaseVelocity2D v = BaseVelocityAt(spec, quarter);
  EXPECT_NEAR(v.linear_W.x(), -0.5, 1e-12);
  EXPECT_NEAR(v.linear_W.y(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(v.yaw_rate, 0.25);
  // clockwise: heading is the direction of travel (-y at angle 0)
  m.angular_speed_radps = -0.25;
  EXPECT_NEAR(BasePoseAt(Spec(m), 0.0).yaw, -M_PI / 2.0, 1e-12);
}

// a square path: (0,0) -> (2,0) -> (2,2), 1 m/s, 1 s yaw blend
WaypointMotion LPath() {
  WaypointMotion m;
  m.points = {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0), Eigen::Vector2d(2, 2)};
  m.speed_mps = 1.0;
  m.yaw_blend_time_s = 1.0;
  return m;
}

TEST(BaseMotionTest, WaypointCornerIsOnThePathWithTheMeanHeading) {
  const BaseMotionSpec spec = Spec(LPath());
  const BasePose2D corner = BasePoseAt(spec, 2.0);
  EXPECT_NEAR(corner.x, 2.0, 1e-12);
  EXPECT_NEAR(corner.y, 0.0, 1e-12);
  EXPECT_NEAR(corner.yaw, M_PI / 4.0, 1e-12);
  // outside the blend window the heading is the segment's
  EXPECT_NEAR(BasePoseAt(spec, 1.0).yaw, 0.0, 1e-12);
  EXPECT_NEAR(BasePoseAt(spec, 1.0).x, 1.0, 1e-12);
  const BasePose2D later = BasePoseAt(spec, 3.0);
  EXPECT_NEAR(later.x, 2.0, 1e-12);
  EXPECT_NEAR(later.y, 1.0, 1e-12);
  EXPECT_NEAR(later.yaw, M_PI / 2.0, 1e-12);
  // after the last point: stopped
  const BasePose2D end = BasePoseAt(spec, 100.0);
  EXPECT_NEAR(end.x, 2.0, 1e-12);
  EXPECT_NEAR(end.y, 2.0, 1e-12);
  EXPECT_EQ(BaseVelocityAt(spec, 100.0).linear_W.norm(), 0.0);
  EXPECT_NEAR(BaseVelocityAt(spec, 2.0).yaw_rate, 1.5 * (M_PI / 2.0), 1e-9);  // smoothstep peak
}

TEST(BaseMotionTest, WaypointYawIsContinuousAndFollowsTravel) {
  WaypointMotion m = LPath();
  m.points.push_back(Eigen::Vector2d(0, 2));
  m.loop = true;  // a 2 m square, counter-clockwise: yaw grows by 2 pi per lap
  m.segment_speeds_mps = {1.0, 0.5, 2.0, 1.0};
  const BaseMotionSpec spec = Spec(m);
  const double lap = 2.0 + 4.0 + 1.0 + 2.0;
  double previous = BasePoseAt(spec, 0.0).yaw;
  const double dt = 1e-3;
  for (double t = dt; t < 2.5 * lap; t += dt) {
    const BasePose2D pose = BasePoseAt(spec, t);
    ASSERT_LT(std::abs(pose.yaw - previous), 0.01) << "yaw jumps at t = " << t;
    // the yaw rate is the derivative of the yaw
    const double rate = BaseVelocityAt(spec, t).yaw_rate;
    ASSERT_NEAR((BasePoseAt(spec, t + 1e-6).yaw - BasePoseAt(spec, t - 1e-6).yaw) / 2e-6, rate,
                1e-3)
        << "t = " << t;
    previous = pose.yaw;
  }
  EXPECT_NEAR(BasePoseAt(spec, 2.0 * lap + 1.0).yaw, 4.0 * M_PI, 1e-9);
  const BasePose2D two_laps = BasePoseAt(spec, 2.0 * lap + 1.0);
  EXPECT_NEAR(two_laps.x, 1.0, 1e-9);
  EXPECT_NEAR(two_laps.y, 0.0, 1e-9);
  // the slow second segment: 0.5 m/s along +y
  EXPECT_NEAR(BaseVelocityAt(spec, 4.0).linear_W.y(), 0.5, 1e-12);
}

TEST(BaseMotionTest, WaypointTurnTakesTheShortWayRound) {
  WaypointMotion m;
  m.points = {Eigen::Vector2d(0, 0), Eigen::Vector2d(-1, 0.1), Eigen::Vector2d(-2, -0.1)};
  m.speed_mps = 1.0;
  const BaseMotionSpec spec = Spec(m);
  const double t_end = 10.0;
  // heading just below pi, then just past it: written as continuous (above pi), not as -pi + ...
  EXPECT_NEAR(BasePoseAt(spec, 0.2).yaw, std::atan2(0.1, -1.0), 1e-12);
  EXPECT_NEAR(BasePoseAt(spec, t_end).yaw, std::atan2(-0.2, -1.0) + 2.0 * M_PI, 1e-12);
}

TEST(BaseMotionTest, ValidationMessagesNameTheField) {
  WaypointMotion m = LPath();
  m.speed_mps = -1.0;
  EXPECT_EQ(ValidationError(Spec(m)), "robot.motion.speed: must be > 0, got -1");
  m = LPath();
  m.points.resize(1);
  EXPECT_EQ(ValidationError(Spec(m)), "robot.motion.points: needs at least 2 points, got 1");
  m = LPath();
  m.segment_speeds_mps = {1.0};
  EXPECT_EQ(ValidationError(Spec(m)),
            "robot.motion.segment_speeds: needs one speed per segment (2), got 1");
  m = LPath();
  m.points[2] = m.points[1];
  EXPECT_EQ(ValidationError(Spec(m)),
            "robot.motion.points[2]: equals points[1]; consecutive waypoints must differ");
  ArcMotion arc;
  arc.radius_m = 0.0;
  arc.angular_speed_radps = 0.0;
  EXPECT_EQ(ValidationError(Spec(arc)),
            "robot.motion.radius: must be > 0, got 0\n"
            "robot.motion.angular_speed: must be a non-zero number, got 0");
  TranslationMotion translation;
  translation.back_and_forth = true;
  translation.distance_m = -2.0;
  EXPECT_EQ(ValidationError(Spec(translation)), "robot.motion.distance: must be > 0, got -2");
  EXPECT_EQ(ValidationError(Spec(LPath())), "no error");
  // issue 13, accepted without a word: speeds of 1e308 m/s
  translation = TranslationMotion();
  translation.velocity_mps = Eigen::Vector2d(1e308, 0.0);
  EXPECT_EQ(ValidationError(Spec(translation)),
            "robot.motion.velocity: must be at most 3 m/s in size, got 1e+308");
  RotationInPlaceMotion spin;
  spin.yaw_rate_radps = -100.0;
  EXPECT_EQ(ValidationError(Spec(spin)),
            "robot.motion.yaw_rate: must be at most 6.3 rad/s in size, got -100");
  ArcMotion fast_arc;
  fast_arc.radius_m = 10.0;
  fast_arc.angular_speed_radps = 1.0;
  EXPECT_EQ(ValidationError(Spec(fast_arc)),
            "robot.motion.angular_speed x radius: must be at most 3 m/s in size, got 10");
  m = LPath();
  m.speed_mps = 4.0;
  EXPECT_EQ(ValidationError(Spec(m)), "robot.motion.speed: must be at most 3 m/s in size, got 4");
  // an invalid spec is a bug when evaluated (the scenario loader validates first)
  EXPECT_THROW(BasePoseAt(Spec(arc), 1.0), InternalError);
}

TEST(BaseMotionTest, BasePoseToIsometryRotatesAboutZ) {
  const Eigen::Isometry3d X_WB = BasePoseToIsometry({1.0, 2.0, M_PI / 2.0});
  const Eigen::Vector3d p = X_WB * Eigen::Vector3d(1.0, 0.0, 1.0);
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(1.0, 3.0, 1.0), 1e-12));
}

}  // namespace
}  // namespace ldt::robot
