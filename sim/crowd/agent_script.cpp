#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "sim/crowd/agent_script.h"
#include "sim/crowd/floor_geometry.h"

// The agents' scripts as they run: steering along routes, advancing tasks (walk, sit, bend, hold,
// present, follow, leave, loop) and choosing postures. Building and spawning the agents is
// agent_spawn.cpp; the forces that move them, social_force.cpp.

namespace ldt::sim {
using namespace crowd_constants;

double WrapAngle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

std::string PeopleField(size_t group, const char* name) {
  return "people[" + std::to_string(group) + "]." + name;
}

FloorPoint RingOffset(int k, double spacing) {
  if (k == 0) return FloorPoint{0, 0};
  const int ring = 1 + (k - 1) / 6;
  const int slot = (k - 1) % 6;
  const double angle = 2 * kPi * slot / 6 + 0.5 * (ring - 1);
  return FloorPoint{ring * spacing * std::cos(angle), ring * spacing * std::sin(angle)};
}

// ---------------------------------------------------------------------------------------------
// steering

void SocialForceModel::SteerAlongPath(int index, const FloorPoint& target, bool stop_at_end,
                                      double* vx, double* vy) {
  Agent& a = agents_[index];
  const AgentState& s = states_[index];
  const FloorPoint here{s.x, s.y};
  const std::optional<FreeZone>& zone = a.zone;
  // (re)plan when the target changed or the route went out of sight
  const bool new_target = !a.has_path || a.path_target.x != target.x || a.path_target.y != target.y;
  bool lost = false;
  if (!new_target && a.path_index < a.path.size()) {
    const FloorPoint& corner = a.path[a.path_index];
    const double d = std::hypot(corner.x - s.x, corner.y - s.y);
    if (d > nav_.CellSize()) {
      // the sight line from one cell ahead: an agent close to a wall stands in a blocked cell
      const double t = nav_.CellSize() / d;
      lost = !nav_.LineOfSight(FloorPoint{s.x + t * (corner.x - s.x), s.y + t * (corner.y - s.y)},
                               corner, zone);
    }
  }
  if (new_target || (lost && time_ - a.last_plan_time >= config_.replan_interval)) {
    a.path = nav_.FindPath(here, target, zone);
    if (a.path.empty()) a.path = {target};
    a.path_index = 0;
    a.path_target = target;
    a.has_path = true;
    a.last_plan_time = time_;
  }
  // pass corners that are reached, or skip to a later one already in sight
  while (a.path_index + 1 < a.path.size()) {
    const FloorPoint& corner = a.path[a.path_index];
    if (std::hypot(corner.x - s.x, corner.y - s.y) < config_.waypoint_tolerance) {
      ++a.path_index;
      continue;
    }
    const FloorPoint& next = a.path[a.path_index + 1];
    const double d = std::hypot(next.x - s.x, next.y - s.y);
    const double t = d > nav_.CellSize() ? nav_.CellSize() / d : 0.0;
    if (nav_.LineOfSight(FloorPoint{s.x + t * (next.x - s.x), s.y + t * (next.y - s.y)}, next,
                         zone)) {
      ++a.path_index;
      continue;
    }
    break;
  }
  const FloorPoint& aim = a.path[std::min(a.path_index, a.path.size() - 1)];
  const double dx = aim.x - s.x, dy = aim.y - s.y;
  const double d = std::hypot(dx, dy);
  if (d < 1e-6) {
    *vx = *vy = 0;
    return;
  }
  double speed = a.desired_speed;
  if (stop_at_end && a.path_index + 1 >= a.path.size()) {
    speed *= std::min(1.0, d / config_.arrival_slowdown);
    if (d < 0.05) speed = 0;
  }
  *vx = speed * dx / d;
  *vy = speed * dy / d;
}

void SocialForceModel::DesiredVelocity(int index, const RobotFloorState& robot, double* vx,
                                       double* vy) {
  Agent& a = agents_[index];
  const AgentState& s = states_[index];
  *vx = *vy = 0;
  if (a.task >= a.tasks.size()) return;
  const Task& t = a.tasks[a.task];
  auto hold_at = [&](const FloorPoint& p) {
    const double dx = p.x - s.x, dy = p.y - s.y;
    const double d = std::hypot(dx, dy);
    if (d < kHoldDeadband) return;
    const double speed = std::min(kHoldMaxSpeed, kHoldGain * d);
    *vx = speed * dx / d;
    *vy = speed * dy / d;
  };
  switch (t.kind) {
    case Task::Kind::kGoTo:
      SteerAlongPath(index, t.point, t.stop, vx, vy);
      break;
    case Task::Kind::kSit:
      if (a.stage == ActionStage::kApproach && a.seat >= 0) {
        const scenes::Seat& seat = scene_.seats[a.seat];
        SteerAlongPath(index, FloorPoint{seat.x, seat.y}, true, vx, vy);
      } else if (a.stage == ActionStage::kStepOff && a.seat >= 0) {
        const scenes::Seat& seat = scene_.seats[a.seat];
        SteerAlongPath(index,
                       FloorPoint{seat.x - kSeatStepOff * std::cos(seat.yaw),
                                  seat.y - kSeatStepOff * std::sin(seat.yaw)},
                       true, vx, vy);
      }
      break;
    case Task::Kind::kHold:
    case Task::Kind::kPresent:
      hold_at(t.point);
      break;
    case Task::Kind::kBend:
      break;
    case Task::Kind::kFollow: {
      const int slot = a.member;
      const int row = slot / 3, col = slot % 3;
      const double back = config_.follow_distance + row * config_.follow_spacing;
      const double side = (col == 0 ? 0.0 : (col == 1 ? 1.0 : -1.0)) * config_.follow_spacing;
      const double c = std::cos(robot.yaw), sn = std::sin(robot.yaw);
      const FloorPoint target{robot.x - back * c - side * sn, robot.y - back * sn + side * c};
      const double dx = target.x - s.x, dy = target.y - s.y;
      const double d = std::hypot(dx, dy);
      if (d > 0.05) {
        const double speed =
            std::min(config_.max_speed_factor * a.desired_speed,
                     a.desired_speed * std::min(1.0, d / config_.arrival_slowdown) +
                         std::hypot(robot.vx, robot.vy));
        *vx = speed * dx / d;
        *vy = speed * dy / d;
      }
      break;
    }
    case Task::Kind::kLeave:
    case Task::Kind::kLoop:
      break;
  }
}

int SocialForceModel::NearestFreeSeat(double x, double y) const {
  int best = -1;
  double best_d = 1e18;
  for (size_t k = 0; k < scene_.seats.size(); ++k) {
    if (seat_owner_[k] >= 0) continue;
    const double d = std::hypot(scene_.seats[k].x - x, scene_.seats[k].y - y);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

double SocialForceModel::FacingNearestObstacle(double x, double y, double fallback,
                                               bool toward) const {
  double best_d = kFacingRange;
  double yaw = fallback;
  for (const scenes::Footprint& f : scene_.obstacles) {
    const double d = DistanceToFootprint(f, x, y);
    if (d >= best_d || d < 1e-6) continue;
    double px, py;
    NearestPointOnFootprint(f, x, y, &px, &py);
    best_d = d;
    yaw = std::atan2(py - y, px - x);
    if (!toward) yaw = WrapAngle(yaw + kPi);
  }
  return yaw;
}

// ---------------------------------------------------------------------------------------------
// tasks and postures

void SocialForceModel::UpdateTasks(double dt) {
  for (size_t i = 0; i < agents_.size(); ++i) {
    Agent& a = agents_[i];
    AgentState& s = states_[i];
    if (!s.present) continue;
    a.task_time += dt;
    // finished tasks hand over to the next one in the same frame (bounded: one loop pass)
    for (int guard = 0; guard < 4 && a.task < a.tasks.size(); ++guard) {
      Task& t = a.tasks[a.task];
      bool done = false;
      switch (t.kind) {
        case Task::Kind::kGoTo:
          done = GoToDone(a, s, t);
          break;
        case Task::Kind::kSit:
          done = AdvanceSit(static_cast<int>(i), t);
          break;
        case Task::Kind::kBend:
          done = AdvanceBend(a, s, t);
          break;
        case Task::Kind::kLeave:
          s.present = false;
          a.gone = true;
          s.vx = s.vy = 0;
          break;
        case Task::Kind::kLoop:
          a.task = 0;
          a.task_time = 0;
          a.stage = ActionStage::kApproach;
          continue;
        case Task::Kind::kHold:
        case Task::Kind::kPresent:
        case Task::Kind::kFollow:
          break;
      }
      if (!done) break;
      ++a.task;
      a.task_time = 0;
      a.stage = ActionStage::kApproach;
      if (a.task < a.tasks.size() && a.tasks[a.task].here)
        a.tasks[a.task].point = FloorPoint{s.x, s.y};
    }
  }
}

bool SocialForceModel::GoToDone(const Agent& a, const AgentState& s, const Task& t) const {
  const double d = std::hypot(t.point.x - s.x, t.point.y - s.y);
  const bool last = a.task + 1 < a.tasks.size() && a.tasks[a.task + 1].kind == Task::Kind::kLeave;
  const double tolerance = (t.stop || last) ? config_.goal_tolerance : config_.waypoint_tolerance;
  const double group_slack = (a.spec.walk_together && !t.stop) ? kGroupWaypointSlack : 0.0;
  return d < tolerance + group_slack ||
         (t.stop && d < 2 * config_.goal_tolerance && a.task_time > kStopTimeout);
}

bool SocialForceModel::AdvanceSit(int index, const Task& t) {
  Agent& a = agents_[index];
  AgentState& s = states_[index];
  switch (a.stage) {
    case ActionStage::kApproach: {
      if (a.seat < 0) {
        a.seat = NearestFreeSeat(s.x, s.y);
        if (a.seat < 0) return true;  // no free seat: wait standing here
        seat_owner_[a.seat] = index;
        const scenes::Seat& seat = scene_.seats[a.seat];
        a.zone = FreeZone{seat.x, seat.y, kSeatZoneRadius};
      }
      const scenes::Seat& seat = scene_.seats[a.seat];
      if (std::hypot(seat.x - s.x, seat.y - s.y) < kSeatReach) {
        a.stage = ActionStage::kAct;
        a.task_time = 0;
        a.act_from = FloorPoint{s.x, s.y};
        a.act_from_yaw = s.yaw;
        a.immovable = true;
        s.vx = s.vy = 0;
      }
      return false;
    }
    case ActionStage::kAct: {
      // slide onto the seat and turn to its facing over sit_down_time, then sit
      const scenes::Seat& seat = scene_.seats[a.seat];
      const double u = std::min(1.0, a.task_time / config_.sit_down_time);
      const double w = u * u * (3 - 2 * u);
      s.x = a.act_from.x + w * (seat.x - a.act_from.x);
      s.y = a.act_from.y + w * (seat.y - a.act_from.y);
      s.seat_height = seat.height;
      if (a.task_time >= t.duration) {
        a.stage = ActionStage::kRise;
        a.task_time = 0;
      }
      return false;
    }
    case ActionStage::kRise:
      if (a.task_time >= config_.stand_up_time) {
        a.stage = ActionStage::kStepOff;
        a.task_time = 0;
        a.immovable = false;
      }
      return false;
    case ActionStage::kStepOff: {
      const scenes::Seat& seat = scene_.seats[a.seat];
      const FloorPoint off{seat.x - kSeatStepOff * std::cos(seat.yaw),
                           seat.y - kSeatStepOff * std::sin(seat.yaw)};
      if (std::hypot(off.x - s.x, off.y - s.y) < config_.goal_tolerance + 0.1 ||
          a.task_time > kStepOffTimeout) {
        seat_owner_[a.seat] = -1;
        a.zone.reset();
        a.seat = -1;
        return true;
      }
      return false;
    }
  }
  return false;
}

bool SocialForceModel::AdvanceBend(Agent& a, AgentState& s, const Task& t) {
  if (a.stage == ActionStage::kApproach) {
    a.stage = ActionStage::kAct;
    a.task_time = 0;
    a.immovable = true;
    s.vx = s.vy = 0;
  } else if (a.stage == ActionStage::kAct && a.task_time >= t.duration) {
    a.stage = ActionStage::kRise;
    a.task_time = 0;
  } else if (a.stage == ActionStage::kRise && a.task_time >= config_.stand_up_time) {
    a.immovable = false;
    return true;
  }
  return false;
}

void SocialForceModel::UpdatePose(int index, double dt) {
  Agent& a = agents_[index];
  AgentState& s = states_[index];
  const Task* t = a.task < a.tasks.size() ? &a.tasks[a.task] : nullptr;
  const double speed = std::hypot(s.vx, s.vy);

  // the posture the script asks for, else walking / standing from the speed (with hysteresis)
  PoseState pose = s.pose;
  if (s.pose == PoseState::kWalk) {
    if (speed < config_.walk_speed_off) pose = PoseState::kStand;
  } else if (speed > config_.walk_speed_on) {
    pose = PoseState::kWalk;
  } else if (s.pose != PoseState::kStand) {
    pose = PoseState::kStand;
  }
  double target_yaw = s.yaw;
  if (speed > config_.walk_speed_off) target_yaw = std::atan2(s.vy, s.vx);
  if (t) ScriptedPose(index, *t, speed, &pose, &target_yaw);
  if (pose != s.pose) {
    s.previous_pose = s.pose;
    s.pose = pose;
    s.pose_time = 0;
  } else {
    s.pose_time += dt;
  }

  // smooth turning: first order toward the target heading, rate-limited
  const double error = WrapAngle(target_yaw - s.yaw);
  double turn = error * (1 - std::exp(-dt / config_.yaw_time_constant));
  turn = std::clamp(turn, -config_.max_yaw_rate * dt, config_.max_yaw_rate * dt);
  s.yaw = WrapAngle(s.yaw + turn);

  // gait phase from the distance walked, cycle length from the speed
  const double cycle = std::clamp(config_.gait_cycle_nominal * std::sqrt(speed / kNominalWalkSpeed),
                                  config_.gait_cycle_min, config_.gait_cycle_max);
  s.gait_cycle_length = cycle;
  if (!a.immovable)
    s.gait_phase = std::fmod(s.gait_phase + 2 * kPi * a.walk_distance / cycle, 2 * kPi);
}

// the posture and heading that task `t` asks of agent `index` (moving at `speed`), over the ones
// from its motion
void SocialForceModel::ScriptedPose(int index, const Task& t, double speed, PoseState* pose,
                                    double* target_yaw) const {
  const Agent& a = agents_[index];
  const AgentState& s = states_[index];
  switch (t.kind) {
    case Task::Kind::kSit:
      if (a.stage == ActionStage::kAct) {
        *pose = PoseState::kSit;
        *target_yaw = scene_.seats[a.seat].yaw;
      } else if (a.stage == ActionStage::kRise) {
        *pose = PoseState::kStand;
        *target_yaw = scene_.seats[a.seat].yaw;
      }
      break;
    case Task::Kind::kBend:
      if (a.stage == ActionStage::kAct) {
        *pose = PoseState::kBend;
        *target_yaw = FacingNearestObstacle(s.x, s.y, s.yaw, true);
      } else {
        *pose = PoseState::kStand;
      }
      break;
    case Task::Kind::kHold:
      if (speed < config_.walk_speed_on && t.face) {
        *target_yaw = std::atan2(t.face->y - s.y, t.face->x - s.x);
        // conversation: members take turns speaking with a gesture
        const Group& group = groups_[a.group];
        const int n = static_cast<int>(group.members.size());
        const int speaker =
            static_cast<int>(std::floor(time_ / config_.converse_turn_time)) % std::max(1, n);
        if (n > 1 && speaker == a.member && *pose != PoseState::kWalk) *pose = PoseState::kGesture;
      }
      break;
    case Task::Kind::kPresent:
      if (speed < config_.walk_speed_on) {
        const double cycle = t.duration + config_.present_pause_time;
        const double phase = std::fmod(a.task_time, cycle);
        const double audience = FacingNearestObstacle(s.x, s.y, s.yaw, false);
        if (phase < t.duration) {
          *pose = PoseState::kGesture;
          *target_yaw = WrapAngle(audience + kPresenterTurn);  // half turned toward the poster
        } else {
          *pose = PoseState::kStand;
          *target_yaw = audience;
        }
      }
      break;
    default:
      break;
  }
}

}  // namespace ldt::sim
