#pragma once
// Base motion patterns of the scenario (the KTP data set's four: still, translation, rotation in
// place, arc; plus waypoint paths). The base pose is a pure function of simulated time t (s):
// no state, so any frame can be computed alone. Poses are of the base frame B (REP-103, on the
// floor) in the world frame W (z up); yaw is continuous in t (not wrapped to (-pi, pi]).
// Times t < 0 are treated as t = 0. Field names in validation messages are the scenario keys.
#include <Eigen/Geometry>
#include <string>
#include <variant>
#include <vector>

namespace ldt::robot {

/// The fastest a base motion may drive, m/s (a service robot: walking pace is about 1.4), and
/// turn, rad/s; faster values are refused, not clamped.
inline constexpr double kMaxBaseSpeedMps = 3.0;
inline constexpr double kMaxBaseYawRateRadps = 6.3;

/// Planar base pose: position (m) and heading (rad, about world z, 0 = world +x).
struct BasePose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// Planar base velocity: linear velocity in the world frame (m/s) and yaw rate (rad/s).
struct BaseVelocity2D {
  Eigen::Vector2d linear_W = Eigen::Vector2d::Zero();
  double yaw_rate = 0.0;
};

/// Stands at pose. Keys: pose {x, y, yaw}.
struct StillMotion {
  BasePose2D pose;
  std::vector<std::string> Validate(const std::string& path_prefix) const;
};

/// Moves from start with a constant velocity, heading fixed at start.yaw (the base drives
/// forwards or backwards without turning). With back_and_forth it shuttles between start and
/// start + distance * velocity/|velocity|. Keys: start, velocity [vx, vy], back_and_forth,
/// distance.
struct TranslationMotion {
  BasePose2D start;
  Eigen::Vector2d velocity_mps = Eigen::Vector2d(0.5, 0.0);  ///< world frame (m/s)
  bool back_and_forth = false;
  double distance_m = 3.0;  ///< one-way travel (m) when back_and_forth
  std::vector<std::string> Validate(const std::string& path_prefix) const;
};

/// Turns on the spot at a constant yaw rate. Keys: pose, yaw_rate.
struct RotationInPlaceMotion {
  BasePose2D pose;
  double yaw_rate_radps = 0.5;
  std::vector<std::string> Validate(const std::string& path_prefix) const;
};

/// Drives around a circle: position centre + radius (cos a, sin a) with a = start_angle +
/// angular_speed t; the heading is the direction of travel (a + pi/2 for a positive speed,
/// a - pi/2 for a negative one). Keys: centre [x, y], radius, angular_speed, start_angle.
struct ArcMotion {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius_m = 2.0;
  double angular_speed_radps = 0.25;  ///< non-zero; > 0 counter-clockwise
  double start_angle_rad = 0.0;
  std::vector<std::string> Validate(const std::string& path_prefix) const;
};

/// Follows the polyline through points at speed (or segment_speeds[i] on segment i), then stops
/// at the last point; with loop it goes on from the last point back to the first, forever. The
/// heading follows the direction of travel and turns smoothly at each corner over yaw_blend_time
/// (s) centred on the corner (a smoothstep, so yaw and yaw rate are continuous; the blend is
/// shortened where a segment is too short for it). Position stays exactly on the polyline.
/// Keys: points [[x, y], ...], speed, segment_speeds, loop, yaw_blend_time.
struct WaypointMotion {
  std::vector<Eigen::Vector2d> points;
  double speed_mps = 0.5;
  std::vector<double> segment_speeds_mps;  ///< empty or one per segment (n-1, or n with loop)
  bool loop = false;
  double yaw_blend_time_s = 1.0;
  std::vector<std::string> Validate(const std::string& path_prefix) const;
};

/// One of the patterns; the scenario parser fills it.
struct BaseMotionSpec {
  std::variant<StillMotion, TranslationMotion, RotationInPlaceMotion, ArcMotion, WaypointMotion>
      pattern = StillMotion{};

  /// The pattern's scenario name: "still", "translation", "rotation", "arc" or "waypoints".
  std::string PatternName() const;
  /// Problems as "<path_prefix>.<key>: <reason>" lines (empty when valid).
  std::vector<std::string> Validate(const std::string& path_prefix) const;
  /// Throws ldt::InputError with all problems, one per line, when there are any.
  void ValidateOrThrow(const std::string& path_prefix) const;
};

/// Base pose at simulated time t (s). The spec must be valid (checked: ldt::InternalError).
BasePose2D BasePoseAt(const BaseMotionSpec& spec, double t);

/// Base velocity at simulated time t (s); at a corner or turnaround, the velocity after it.
BaseVelocity2D BaseVelocityAt(const BaseMotionSpec& spec, double t);

/// The 3D pose X_WB of a planar base pose (z = 0, rotation about world z).
Eigen::Isometry3d BasePoseToIsometry(const BasePose2D& pose);

}  // namespace ldt::robot
