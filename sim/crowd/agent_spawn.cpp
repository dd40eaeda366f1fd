#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "sim/crowd/agent_script.h"

// The agents from the crowd script: checking each people group against the scene, drawing the
// agents' speeds and seeds, and spawning them with their places and task lists. Running the
// scripts is agent_script.cpp; the forces, social_force.cpp.

namespace ldt::sim {
using namespace crowd_constants;

// ---------------------------------------------------------------------------------------------
// agents from the crowd script

// people[g] checked against the scene; throws ldt::InputError naming "people[g].field"
void SocialForceModel::CheckGroupSpec(size_t g, const PeopleGroupSpec& p) const {
  if (p.count < 1)
    throw InputError(PeopleField(g, "count") + ": must be >= 1, got " + std::to_string(p.count));
  if (!p.spawn_region && !p.spawn_point) {
    throw InputError(PeopleField(g, "spawn") + ": needs spawn_region or spawn_point");
  }
  if (p.spawn_region && p.spawn_point) {
    throw InputError(PeopleField(g, "spawn") + ": give spawn_region or spawn_point, not both");
  }
  try {
    if (p.spawn_region) scenes::FindRegion(scene_, *p.spawn_region);
  } catch (const InputError& e) {
    throw InputError(PeopleField(g, "spawn_region") + ": " + e.what());
  }
  try {
    if (p.goal_region) scenes::FindRegion(scene_, *p.goal_region);
  } catch (const InputError& e) {
    throw InputError(PeopleField(g, "goal_region") + ": " + e.what());
  }
  if (p.behaviour == Behaviour::kSit && scene_.seats.empty()) {
    throw InputError(PeopleField(g, "behaviour") + ": sit needs seats, scene \"" + scene_.name +
                     "\" has none");
  }
  if (p.start_time < 0 || p.spawn_interval < 0) {
    throw InputError(PeopleField(g, p.start_time < 0 ? "start_time" : "spawn_interval") +
                     ": must be >= 0");
  }
  if (p.speed && !(*p.speed > 0)) {
    throw InputError(PeopleField(g, "speed") + ": must be > 0, got " + std::to_string(*p.speed));
  }
  if (!(p.action_duration > 0)) {
    throw InputError(PeopleField(g, "action_duration") + ": must be > 0, got " +
                     std::to_string(p.action_duration));
  }
}

void SocialForceModel::BuildAgents(const CrowdSpec& spec) {
  std::mt19937_64 speed_rng(seed_ ^ 0xC0FFEE5EEDULL);
  std::normal_distribution<double> speed(config_.desired_speed_mean, config_.desired_speed_std);
  int total = 0;
  for (size_t g = 0; g < spec.groups.size(); ++g) {
    const PeopleGroupSpec& p = spec.groups[g];
    CheckGroupSpec(g, p);

    Group group;
    group.together = p.walk_together || p.behaviour == Behaviour::kConverse;
    group.rng.seed(seed_ ^ (0xA5A5A5A5ULL + 0x9E3779B97F4A7C15ULL * (g + 1)));
    double group_speed = 0;
    for (int k = 0; k < p.count; ++k) {
      Agent agent;
      agent.group = static_cast<int>(g);
      agent.member = k;
      agent.spec = p;
      double v = p.speed ? *p.speed : speed(speed_rng);
      v = std::clamp(v, config_.desired_speed_min, config_.desired_speed_max);
      if (p.speed) v = *p.speed;
      // members of a walking group share one pace (the first member's)
      if (group.together && k == 0) group_speed = v;
      agent.desired_speed = group.together ? group_speed : v;
      agent.enter_time = p.start_time + k * p.spawn_interval;
      agent.rng.seed(seed_ ^ (0x51A7E5ULL + 0x9E3779B97F4A7C15ULL * (agents_.size() + 1)));
      group.members.push_back(static_cast<int>(agents_.size()));
      AgentState state;
      state.id = static_cast<int>(agents_.size()) + 1;
      state.present = false;
      state.group_index = static_cast<int>(g);
      state.gait_cycle_length = config_.gait_cycle_nominal;
      states_.push_back(state);
      agents_.push_back(std::move(agent));
      ++total;
    }
    if (p.behaviour == Behaviour::kConverse) {
      group.converse_radius =
          std::max(kConverseMinRadius, p.count * kConverseArcPerMember / (2 * kPi));
      group.converse_phase = std::uniform_real_distribution<double>(0, 2 * kPi)(group.rng);
    }
    groups_.push_back(std::move(group));
  }
  if (total == 0) throw InputError("people: the crowd script places no agents");
  xs_.assign(agents_.size(), 0);
  ys_.assign(agents_.size(), 0);
}

FloorPoint SocialForceModel::SampleInRegion(const scenes::Region& r, std::mt19937_64& rng,
                                            bool avoid_people) const {
  std::uniform_real_distribution<double> ux(r.min_x, r.max_x), uy(r.min_y, r.max_y);
  FloorPoint best{0.5 * (r.min_x + r.max_x), 0.5 * (r.min_y + r.max_y)};
  double best_clearance = -1;
  for (int attempt = 0; attempt < kSampleAttempts; ++attempt) {
    const FloorPoint p{ux(rng), uy(rng)};
    if (!nav_.IsFree(p.x, p.y)) continue;
    double clearance = 1e9;
    if (avoid_people) {
      for (size_t j = 0; j < agents_.size(); ++j) {
        if (!states_[j].present) continue;
        clearance = std::min(clearance, std::hypot(states_[j].x - p.x, states_[j].y - p.y));
      }
    }
    if (clearance >= 2 * config_.body_radius + kSpawnClearance) return p;
    if (clearance > best_clearance) {
      best_clearance = clearance;
      best = p;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// spawning

void SocialForceModel::Spawn(int index) {
  Agent& a = agents_[index];
  AgentState& s = states_[index];
  const PeopleGroupSpec& p = a.spec;
  a.spawned = true;
  s.present = true;

  const std::optional<FloorPoint> slot = GroupTargets(index);
  const bool converse_in_place = slot && p.waypoints.empty() && !p.goal_region;
  const FloorPoint start = converse_in_place ? *slot : StartPoint(index);
  a.spawn_point = start;
  s.x = start.x;
  s.y = start.y;
  s.vx = s.vy = 0;
  s.pose = PoseState::kStand;
  s.pose_time = 0;
  s.gait_phase = std::uniform_real_distribution<double>(0, 2 * kPi)(a.rng);

  BuildScript(index, start, slot, converse_in_place);
  // initial heading: toward the first target, else seeded
  s.yaw = std::uniform_real_distribution<double>(-kPi, kPi)(a.rng);
  if (!a.tasks.empty() && a.tasks.front().kind == Task::Kind::kGoTo) {
    const FloorPoint& t = a.tasks.front().point;
    if (std::hypot(t.x - s.x, t.y - s.y) > 0.1) s.yaw = std::atan2(t.y - s.y, t.x - s.x);
  } else if (a.tasks.front().face) {
    s.yaw = std::atan2(a.tasks.front().face->y - s.y, a.tasks.front().face->x - s.x);
  }
  a.task = 0;
  a.task_time = 0;
}

// the group's shared targets, drawn when its first member enters; returns agent `index`'s place
// in its conversation ring (conversations only)
std::optional<FloorPoint> SocialForceModel::GroupTargets(int index) {
  const Agent& a = agents_[index];
  Group& group = groups_[a.group];
  const PeopleGroupSpec& p = a.spec;
  if (p.goal_region && group.together && !group.shared_goal) {
    group.shared_goal =
        SampleInRegion(scenes::FindRegion(scene_, *p.goal_region), group.rng, false);
  }
  if (p.behaviour == Behaviour::kConverse && !group.converse_centre) {
    if (group.shared_goal)
      group.converse_centre = group.shared_goal;
    else if (!p.waypoints.empty())
      group.converse_centre = p.waypoints.back();
    else if (p.spawn_point)
      group.converse_centre = p.spawn_point;
    else {
      const scenes::Region& r = scenes::FindRegion(scene_, *p.spawn_region);
      group.converse_centre = FloorPoint{0.5 * (r.min_x + r.max_x), 0.5 * (r.min_y + r.max_y)};
    }
  }
  if (p.behaviour == Behaviour::kConverse) {
    const double angle = group.converse_phase + 2 * kPi * a.member / p.count;
    return FloorPoint{group.converse_centre->x + group.converse_radius * std::cos(angle),
                      group.converse_centre->y + group.converse_radius * std::sin(angle)};
  }
  return std::nullopt;
}

// where agent `index` appears: the first free spot on rings around its spawn point, else a free
// spot sampled in its spawn region
FloorPoint SocialForceModel::StartPoint(int index) {
  Agent& a = agents_[index];
  const PeopleGroupSpec& p = a.spec;
  FloorPoint start;
  if (p.spawn_point) {
    start = *p.spawn_point;
    for (int k = 0; k < kSpawnRingSlots; ++k) {
      const FloorPoint off = RingOffset(k, 2 * config_.body_radius + kSpawnClearance);
      const FloorPoint c{p.spawn_point->x + off.x, p.spawn_point->y + off.y};
      bool clear = true;
      for (size_t j = 0; j < agents_.size() && clear; ++j) {
        if (static_cast<int>(j) != index && states_[j].present &&
            std::hypot(states_[j].x - c.x, states_[j].y - c.y) < 2 * config_.body_radius + 0.05) {
          clear = false;
        }
      }
      if (clear) {
        start = c;
        break;
      }
    }
  } else {
    start = SampleInRegion(scenes::FindRegion(scene_, *p.spawn_region), a.rng, true);
  }
  return start;
}

// agent `index`'s task list: waypoints, then the goal, then the behaviour's terminal tasks
void SocialForceModel::BuildScript(int index, const FloorPoint& start,
                                   const std::optional<FloorPoint>& slot, bool converse_in_place) {
  Agent& a = agents_[index];
  const Group& group = groups_[a.group];
  const PeopleGroupSpec& p = a.spec;
  for (const FloorPoint& w : p.waypoints) a.tasks.push_back(Task::GoTo(w, false));
  if (p.goal_region && !p.loop) {
    FloorPoint goal = group.shared_goal ? *group.shared_goal
                                        : SampleInRegion(scenes::FindRegion(scene_, *p.goal_region),
                                                         a.rng, false);
    if (group.shared_goal && p.behaviour != Behaviour::kConverse) {
      // members of a group spread around the shared goal
      const FloorPoint off = RingOffset(a.member, kGoalSpread);
      const FloorPoint spread{goal.x + off.x, goal.y + off.y};
      goal = nav_.IsFree(spread.x, spread.y) ? spread : goal;
    }
    a.tasks.push_back(Task::GoTo(goal, false));
  }
  const bool stops = p.behaviour == Behaviour::kWalk ? !(p.leave_at_end || p.loop)
                                                     : p.behaviour != Behaviour::kSit;
  if (!a.tasks.empty() && a.tasks.back().kind == Task::Kind::kGoTo) a.tasks.back().stop = stops;
  const FloorPoint last = a.tasks.empty() ? start : a.tasks.back().point;
  AppendTerminalTasks(index, start, last, slot, converse_in_place);
}

// the behaviour's last tasks for agent `index`, whose earlier tasks end at `last`
void SocialForceModel::AppendTerminalTasks(int index, const FloorPoint& start,
                                           const FloorPoint& last,
                                           const std::optional<FloorPoint>& slot,
                                           bool converse_in_place) {
  Agent& a = agents_[index];
  const Group& group = groups_[a.group];
  const PeopleGroupSpec& p = a.spec;
  Task terminal;
  auto leave_or_hold = [&]() {
    if (p.leave_at_end) {
      a.tasks.push_back(Task::GoTo(start, false));
      terminal.kind = Task::Kind::kLeave;
    } else {
      terminal.kind = Task::Kind::kHold;
      terminal.here = true;
    }
    a.tasks.push_back(terminal);
  };
  switch (p.behaviour) {
    case Behaviour::kWalk:
      if (p.loop && !p.waypoints.empty()) {
        terminal.kind = Task::Kind::kLoop;
      } else if (p.leave_at_end && !a.tasks.empty()) {
        terminal.kind = Task::Kind::kLeave;
      } else {
        terminal.kind = Task::Kind::kHold;
        terminal.point = last;
      }
      a.tasks.push_back(terminal);
      break;
    case Behaviour::kStand:
      terminal.kind = Task::Kind::kHold;
      terminal.point = last;
      a.tasks.push_back(terminal);
      break;
    case Behaviour::kConverse:
      if (!converse_in_place) a.tasks.push_back(Task::GoTo(*slot, true));
      terminal.kind = Task::Kind::kHold;
      terminal.point = *slot;
      terminal.face = group.converse_centre;
      a.tasks.push_back(terminal);
      break;
    case Behaviour::kSit: {
      Task sit;
      sit.kind = Task::Kind::kSit;
      sit.duration = p.action_duration;
      a.tasks.push_back(sit);
      leave_or_hold();
      break;
    }
    case Behaviour::kBend: {
      Task bend;
      bend.kind = Task::Kind::kBend;
      bend.duration = p.action_duration;
      bend.point = last;
      a.tasks.push_back(bend);
      leave_or_hold();
      break;
    }
    case Behaviour::kPresent:
      terminal.kind = Task::Kind::kPresent;
      terminal.point = last;
      terminal.duration = p.action_duration;
      a.tasks.push_back(terminal);
      break;
    case Behaviour::kFollowRobot:
      terminal.kind = Task::Kind::kFollow;
      a.tasks.push_back(terminal);
      break;
  }
}

}  // namespace ldt::sim
