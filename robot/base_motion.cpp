#include "robot/base_motion.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace ldt::robot {
namespace {

std::string Key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string Num(double value) {
  std::ostringstream os;
  os << value;
  return os.str();
}

void CheckFinite(const std::string& path, double value, std::vector<std::string>* problems) {
  if (!std::isfinite(value))
    problems->push_back(path + ": must be a finite number, got " + Num(value));
}

void CheckPositive(const std::string& path, double value, std::vector<std::string>* problems) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    problems->push_back(path + ": must be > 0, got " + Num(value));
  }
}

// |value| <= limit (a speed or a turn rate); `unit` for the message
void CheckAtMost(const std::string& path, double value, double limit, const char* unit,
                 std::vector<std::string>* problems) {
  if (std::isfinite(value) && std::fabs(value) > limit)
    problems->push_back(path + ": must be at most " + Num(limit) + " " + unit + " in size, got " +
                        Num(value));
}

void CheckPose(const std::string& path, const BasePose2D& pose,
               std::vector<std::string>* problems) {
  CheckFinite(Key(path, "x"), pose.x, problems);
  CheckFinite(Key(path, "y"), pose.y, problems);
  CheckFinite(Key(path, "yaw"), pose.yaw, problems);
}

// angle in (-pi, pi]
double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

// ---- waypoints ---------------------------------------------------------------------------------

// the polyline as timed segments, headings unwrapped along the path
struct WaypointPath {
  struct Segment {
    Eigen::Vector2d from, to;
    double speed = 0.0;    // m/s
    double start_s = 0.0;  // time the segment starts within a lap (s)
    double duration_s = 0.0;
    double heading = 0.0;  // rad, unwrapped
  };
  std::vector<Segment> segments;
  double lap_s = 0.0;     // time of one pass (s)
  double lap_turn = 0.0;  // heading gained per lap when looping (rad, a multiple of 2 pi)
  bool loop = false;
  double blend_s = 0.0;
};

WaypointPath BuildPath(const WaypointMotion& m) {
  WaypointPath path;
  path.loop = m.loop;
  path.blend_s = m.yaw_blend_time_s;
  const size_t n = m.points.size();
  const size_t count = m.loop ? n : n - 1;
  double heading = 0.0;
  for (size_t i = 0; i < count; ++i) {
    WaypointPath::Segment s;
    s.from = m.points[i];
    s.to = m.points[(i + 1) % n];
    s.speed = m.segment_speeds_mps.empty() ? m.speed_mps : m.segment_speeds_mps[i];
    s.start_s = path.lap_s;
    s.duration_s = (s.to - s.from).norm() / s.speed;
    const Eigen::Vector2d d = s.to - s.from;
    const double direction = std::atan2(d.y(), d.x());
    heading = i == 0 ? direction : heading + WrapAngle(direction - heading);
    s.heading = heading;
    path.lap_s += s.duration_s;
    path.segments.push_back(s);
  }
  if (m.loop) {
    const double first = path.segments.front().heading;
    const double next_lap_first = heading + WrapAngle(first - heading);
    path.lap_turn = next_lap_first - first;
  }
  return path;
}

struct PathState {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
  double yaw = 0.0;
  double yaw_rate = 0.0;
};

// half-width (s) of the yaw blend at the corner between segments a and b
double BlendHalfWidth(const WaypointPath& path, const WaypointPath::Segment& a,
                      const WaypointPath::Segment& b) {
  return std::min({path.blend_s / 2.0, a.duration_s / 2.0, b.duration_s / 2.0});
}

// heading ha before, hb after a corner at tau = 0, blended over [-w, w] with a smoothstep
void Blend(double ha, double hb, double tau, double w, double* yaw, double* yaw_rate) {
  if (w <= 0.0) {
    *yaw = tau < 0.0 ? ha : hb;
    *yaw_rate = 0.0;
    return;
  }
  const double x = std::clamp((tau + w) / (2.0 * w), 0.0, 1.0);
  *yaw = ha + (hb - ha) * x * x * (3.0 - 2.0 * x);
  *yaw_rate = (hb - ha) * 6.0 * x * (1.0 - x) / (2.0 * w);
}

PathState EvaluatePath(const WaypointPath& path, double t) {
  const size_t count = path.segments.size();
  PathState state;
  // past the end of an open path: stopped at the last point
  if (!path.loop && t >= path.lap_s) {
    const WaypointPath::Segment& last = path.segments.back();
    state.position = last.to;
    state.velocity.setZero();
    state.yaw = last.heading;
    return state;
  }
  const double lap = path.loop ? std::floor(t / path.lap_s) : 0.0;
  const double t_lap = t - lap * path.lap_s;
  size_t i = 0;
  while (i + 1 < count && t_lap >= path.segments[i + 1].start_s) ++i;
  const WaypointPath::Segment& seg = path.segments[i];
  const double s = t_lap - seg.start_s;
  const Eigen::Vector2d direction = (seg.to - seg.from).normalized();
  state.position = seg.from + direction * (seg.speed * std::min(s, seg.duration_s));
  state.velocity = direction * seg.speed;
  const double lap_offset = lap * path.lap_turn;
  state.yaw = seg.heading + lap_offset;

  // the corner at the start of this segment (none at the very start of the path)
  const bool has_previous = i > 0 || (path.loop && lap > 0.0);
  if (has_previous) {
    const WaypointPath::Segment& prev = i > 0 ? path.segments[i - 1] : path.segments.back();
    const double prev_heading = i > 0 ? prev.heading : prev.heading - path.lap_turn;
    const double w = BlendHalfWidth(path, prev, seg);
    if (s < w) {
      Blend(prev_heading + lap_offset, seg.heading + lap_offset, s, w, &state.yaw, &state.yaw_rate);
      return state;
    }
  }
  // the corner at the end of this segment (none at the end of an open path)
  const bool has_next = i + 1 < count || path.loop;
  if (has_next) {
    const WaypointPath::Segment& next =
        i + 1 < count ? path.segments[i + 1] : path.segments.front();
    const double next_heading = i + 1 < count ? next.heading : next.heading + path.lap_turn;
    const double w = BlendHalfWidth(path, seg, next);
    const double tau = s - seg.duration_s;
    if (tau > -w) {
      Blend(seg.heading + lap_offset, next_heading + lap_offset, tau, w, &state.yaw,
            &state.yaw_rate);
    }
  }
  return state;
}

// ---- all patterns
// --------------------------------------------------------------------------------

struct MotionState {
  BasePose2D pose;
  BaseVelocity2D velocity;
};

MotionState Evaluate(const StillMotion& m, double) {
  return {m.pose, {}};
}

MotionState Evaluate(const TranslationMotion& m, double t) {
  MotionState state;
  state.pose = m.start;
  const double speed = m.velocity_mps.norm();
  if (!m.back_and_forth || speed == 0.0) {
    state.pose.x += m.velocity_mps.x() * t;
    state.pose.y += m.velocity_mps.y() * t;
    state.velocity.linear_W = m.velocity_mps;
    return state;
  }
  // triangle wave between start (s = 0) and the far end (s = distance)
  const double leg_s = m.distance_m / speed;
  const double phase = std::fmod(t, 2.0 * leg_s);
  const Eigen::Vector2d direction = m.velocity_mps / speed;
  const bool outbound = phase < leg_s;
  const double travelled = outbound ? speed * phase : m.distance_m - speed * (phase - leg_s);
  state.pose.x += direction.x() * travelled;
  state.pose.y += direction.y() * travelled;
  state.velocity.linear_W = outbound ? m.velocity_mps : Eigen::Vector2d(-m.velocity_mps);
  return state;
}

MotionState Evaluate(const RotationInPlaceMotion& m, double t) {
  MotionState state;
  state.pose = m.pose;
  state.pose.yaw += m.yaw_rate_radps * t;
  state.velocity.yaw_rate = m.yaw_rate_radps;
  return state;
}

MotionState Evaluate(const ArcMotion& m, double t) {
  const double angle = m.start_angle_rad + m.angular_speed_radps * t;
  const double w = m.angular_speed_radps;
  MotionState state;
  state.pose.x = m.centre.x() + m.radius_m * std::cos(angle);
  state.pose.y = m.centre.y() + m.radius_m * std::sin(angle);
  state.pose.yaw = angle + (w > 0.0 ? M_PI / 2.0 : -M_PI / 2.0);
  state.velocity.linear_W = Eigen::Vector2d(-std::sin(angle), std::cos(angle)) * (m.radius_m * w);
  state.velocity.yaw_rate = w;
  return state;
}

MotionState Evaluate(const WaypointMotion& m, double t) {
  const PathState path_state = EvaluatePath(BuildPath(m), t);
  MotionState state;
  state.pose = {path_state.position.x(), path_state.position.y(), path_state.yaw};
  state.velocity.linear_W = path_state.velocity;
  state.velocity.yaw_rate = path_state.yaw_rate;
  return state;
}

MotionState EvaluateSpec(const BaseMotionSpec& spec, double t) {
  const std::vector<std::string> problems = spec.Validate("motion");
  LDT_CHECK(problems.empty(), "invalid base motion: " << problems.front());
  const double time = std::max(t, 0.0);
  return std::visit([time](const auto& m) { return Evaluate(m, time); }, spec.pattern);
}

}  // namespace

std::vector<std::string> StillMotion::Validate(const std::string& path_prefix) const {
  std::vector<std::string> problems;
  CheckPose(Key(path_prefix, "pose"), pose, &problems);
  return problems;
}

std::vector<std::string> TranslationMotion::Validate(const std::string& path_prefix) const {
  std::vector<std::string> problems;
  CheckPose(Key(path_prefix, "start"), start, &problems);
  CheckFinite(Key(path_prefix, "velocity[0]"), velocity_mps.x(), &problems);
  CheckFinite(Key(path_prefix, "velocity[1]"), velocity_mps.y(), &problems);
  if (velocity_mps.allFinite())
    CheckAtMost(Key(path_prefix, "velocity"), std::hypot(velocity_mps.x(), velocity_mps.y()),
                kMaxBaseSpeedMps, "m/s", &problems);
  if (back_and_forth) {
    CheckPositive(Key(path_prefix, "distance"), distance_m, &problems);
    if (velocity_mps.norm() == 0.0) {
      problems.push_back(Key(path_prefix, "velocity") + ": must be non-zero with back_and_forth");
    }
  }
  return problems;
}

std::vector<std::string> RotationInPlaceMotion::Validate(const std::string& path_prefix) const {
  std::vector<std::string> problems;
  CheckPose(Key(path_prefix, "pose"), pose, &problems);
  CheckFinite(Key(path_prefix, "yaw_rate"), yaw_rate_radps, &problems);
  CheckAtMost(Key(path_prefix, "yaw_rate"), yaw_rate_radps, kMaxBaseYawRateRadps, "rad/s",
              &problems);
  return problems;
}

std::vector<std::string> ArcMotion::Validate(const std::string& path_prefix) const {
  std::vector<std::string> problems;
  CheckFinite(Key(path_prefix, "centre[0]"), centre.x(), &problems);
  CheckFinite(Key(path_prefix, "centre[1]"), centre.y(), &problems);
  CheckPositive(Key(path_prefix, "radius"), radius_m, &problems);
  CheckFinite(Key(path_prefix, "start_angle"), start_angle_rad, &problems);
  if (!std::isfinite(angular_speed_radps) || angular_speed_radps == 0.0) {
    problems.push_back(Key(path_prefix, "angular_speed") + ": must be a non-zero number, got " +
                       Num(angular_speed_radps));
  }
  CheckAtMost(Key(path_prefix, "angular_speed"), angular_speed_radps, kMaxBaseYawRateRadps, "rad/s",
              &problems);
  if (radius_m > 0 && std::isfinite(radius_m))
    CheckAtMost(Key(path_prefix, "angular_speed") + " x radius", angular_speed_radps * radius_m,
                kMaxBaseSpeedMps, "m/s", &problems);
  return problems;
}

std::vector<std::string> WaypointMotion::Validate(const std::string& path_prefix) const {
  std::vector<std::string> problems;
  const std::string points_key = Key(path_prefix, "points");
  if (points.size() < 2) {
    problems.push_back(points_key + ": needs at least 2 points, got " +
                       std::to_string(points.size()));
    return problems;
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string key = points_key + "[" + std::to_string(i) + "]";
    if (!points[i].allFinite()) {
      problems.push_back(key + ": must be finite numbers");
    } else if (i > 0 && (points[i] - points[i - 1]).norm() < 1e-9) {
      problems.push_back(key + ": equals points[" + std::to_string(i - 1) +
                         "]; consecutive waypoints must differ");
    }
  }
  if (loop && (points.back() - points.front()).norm() < 1e-9) {
    problems.push_back(points_key +
                       ": with loop the last point must differ from the first "
                       "(the closing segment is added)");
  }
  const size_t segments = loop ? points.size() : points.size() - 1;
  if (segment_speeds_mps.empty()) {
    CheckPositive(Key(path_prefix, "speed"), speed_mps, &problems);
    CheckAtMost(Key(path_prefix, "speed"), speed_mps, kMaxBaseSpeedMps, "m/s", &problems);
  } else if (segment_speeds_mps.size() != segments) {
    problems.push_back(Key(path_prefix, "segment_speeds") + ": needs one speed per segment (" +
                       std::to_string(segments) + "), got " +
                       std::to_string(segment_speeds_mps.size()));
  } else {
    for (size_t i = 0; i < segments; ++i) {
      const std::string key = Key(path_prefix, "segment_speeds[" + std::to_string(i) + "]");
      CheckPositive(key, segment_speeds_mps[i], &problems);
      CheckAtMost(key, segment_speeds_mps[i], kMaxBaseSpeedMps, "m/s", &problems);
    }
  }
  if (!(yaw_blend_time_s >= 0.0) || !std::isfinite(yaw_blend_time_s)) {
    problems.push_back(Key(path_prefix, "yaw_blend_time") + ": must be >= 0, got " +
                       Num(yaw_blend_time_s));
  }
  return problems;
}

std::string BaseMotionSpec::PatternName() const {
  switch (pattern.index()) {
    case 0:
      return "still";
    case 1:
      return "translation";
    case 2:
      return "rotation";
    case 3:
      return "arc";
    default:
      return "waypoints";
  }
}

std::vector<std::string> BaseMotionSpec::Validate(const std::string& path_prefix) const {
  return std::visit([&](const auto& m) { return m.Validate(path_prefix); }, pattern);
}

void BaseMotionSpec::ValidateOrThrow(const std::string& path_prefix) const {
  const std::vector<std::string> problems = Validate(path_prefix);
  if (problems.empty()) return;
  std::string text;
  for (const std::string& p : problems) text += (text.empty() ? "" : "\n") + p;
  throw InputError(text);
}

BasePose2D BasePoseAt(const BaseMotionSpec& spec, double t) {
  return EvaluateSpec(spec, t).pose;
}

BaseVelocity2D BaseVelocityAt(const BaseMotionSpec& spec, double t) {
  return EvaluateSpec(spec, t).velocity;
}

Eigen::Isometry3d BasePoseToIsometry(const BasePose2D& pose) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  X_WB.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WB;
}

}  // namespace ldt::robot
