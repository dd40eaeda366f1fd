#include "sim/crowd/social_force.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "sim/crowd/floor_geometry.h"

namespace ldt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kObstacleCell = 1.0;  // m, cell of the obstacle lookup grid

double WrapAngle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

std::string Field(size_t group, const char* name) {
  return "people[" + std::to_string(group) + "]." + name;
}

// ring offsets (m) for placing several people around one point
FloorPoint RingOffset(int k, double spacing) {
  if (k == 0) return FloorPoint{0, 0};
  const int ring = 1 + (k - 1) / 6;
  const int slot = (k - 1) % 6;
  const double angle = 2 * kPi * slot / 6 + 0.5 * (ring - 1);
  return FloorPoint{ring * spacing * std::cos(angle), ring * spacing * std::sin(angle)};
}

void CheckPositive(double value, const char* name) {
  if (!(value > 0)) {
    std::ostringstream os;
    os << "social_force." << name << ": must be > 0, got " << value;
    throw InputError(os.str());
  }
}

void CheckNonNegative(double value, const char* name) {
  if (!(value >= 0)) {
    std::ostringstream os;
    os << "social_force." << name << ": must be >= 0, got " << value;
    throw InputError(os.str());
  }
}

}  // namespace

void SocialForceConfig::Validate() const {
  CheckPositive(desired_speed_mean, "desired_speed_mean");
  CheckNonNegative(desired_speed_std, "desired_speed_std");
  CheckPositive(desired_speed_min, "desired_speed_min");
  if (!(desired_speed_max >= desired_speed_min)) {
    std::ostringstream os;
    os << "social_force.desired_speed_max: must be >= desired_speed_min (" << desired_speed_min
       << "), got " << desired_speed_max;
    throw InputError(os.str());
  }
  CheckPositive(relaxation_time, "relaxation_time");
  CheckPositive(body_radius, "body_radius");
  if (!(max_speed_factor >= 1.0)) {
    std::ostringstream os;
    os << "social_force.max_speed_factor: must be >= 1, got " << max_speed_factor;
    throw InputError(os.str());
  }
  CheckNonNegative(agent_strength, "agent_strength");
  CheckPositive(agent_range, "agent_range");
  if (!(anisotropy >= 0 && anisotropy <= 1)) {
    std::ostringstream os;
    os << "social_force.anisotropy: must be in [0, 1], got " << anisotropy;
    throw InputError(os.str());
  }
  CheckPositive(agent_cutoff, "agent_cutoff");
  CheckNonNegative(obstacle_strength, "obstacle_strength");
  CheckPositive(obstacle_range, "obstacle_range");
  CheckPositive(obstacle_cutoff, "obstacle_cutoff");
  CheckNonNegative(group_gaze_strength, "group_gaze_strength");
  CheckNonNegative(group_attraction_strength, "group_attraction_strength");
  CheckNonNegative(group_repulsion_strength, "group_repulsion_strength");
  CheckPositive(group_vision_half_angle, "group_vision_half_angle");
  CheckNonNegative(overlap_tolerance, "overlap_tolerance");
  if (projection_iterations < 0) {
    throw InputError("social_force.projection_iterations: must be >= 0, got " +
                     std::to_string(projection_iterations));
  }
  CheckPositive(max_substep, "max_substep");
  CheckPositive(nav_cell_size, "nav_cell_size");
  CheckNonNegative(nav_clearance, "nav_clearance");
  CheckPositive(waypoint_tolerance, "waypoint_tolerance");
  CheckPositive(goal_tolerance, "goal_tolerance");
  CheckPositive(arrival_slowdown, "arrival_slowdown");
  CheckNonNegative(replan_interval, "replan_interval");
  CheckPositive(walk_speed_on, "walk_speed_on");
  if (!(walk_speed_off >= 0 && walk_speed_off <= walk_speed_on)) {
    std::ostringstream os;
    os << "social_force.walk_speed_off: must be in [0, walk_speed_on], got " << walk_speed_off;
    throw InputError(os.str());
  }
  CheckPositive(yaw_time_constant, "yaw_time_constant");
  CheckPositive(max_yaw_rate, "max_yaw_rate");
  CheckPositive(gait_cycle_nominal, "gait_cycle_nominal");
  CheckPositive(gait_cycle_min, "gait_cycle_min");
  if (!(gait_cycle_max >= gait_cycle_min)) {
    std::ostringstream os;
    os << "social_force.gait_cycle_max: must be >= gait_cycle_min (" << gait_cycle_min << "), got "
       << gait_cycle_max;
    throw InputError(os.str());
  }
  CheckPositive(sit_down_time, "sit_down_time");
  CheckPositive(stand_up_time, "stand_up_time");
  CheckNonNegative(present_pause_time, "present_pause_time");
  CheckPositive(converse_turn_time, "converse_turn_time");
  CheckPositive(follow_distance, "follow_distance");
  CheckPositive(follow_spacing, "follow_spacing");
}

// ---------------------------------------------------------------------------------------------
// internal state

// one step of an agent's script, executed in order
struct SocialForceModel::Task {
  enum class Kind {
    kGoTo,     // walk to `point` (stop there when `stop` is set)
    kSit,      // find the nearest free seat, sit for `duration`, stand up, step off the chair
    kBend,     // bend over at the current spot for `duration`, then straighten up
    kHold,     // stand at `point` forever (conversations face `face`)
    kPresent,  // stand at `point`, gesture bouts of `duration` with pauses, forever
    kFollow,   // follow the robot in formation, forever
    kLeave,    // disappear
    kLoop,     // jump back to the first task
  };
  Kind kind = Kind::kHold;
  FloorPoint point;
  bool stop = false;
  double duration = 0;
  std::optional<FloorPoint> face;  // a point to face while holding
  bool here = false;               // kHold: hold wherever the agent is when the task begins
};

struct SocialForceModel::Group {
  std::vector<int> members;  // agent indices
  bool together = false;
  std::optional<FloorPoint> shared_goal;   // sampled once for the group
  std::optional<FloorPoint> converse_centre;
  double converse_radius = 0.6;
  double converse_phase = 0;  // rad, ring rotation
  std::mt19937_64 rng;
};

struct SocialForceModel::Agent {
  int group = 0;
  int member = 0;
  PeopleGroupSpec spec;
  double desired_speed = 1.34;
  double enter_time = 0;
  bool spawned = false;
  bool gone = false;
  std::mt19937_64 rng;
  FloorPoint spawn_point;

  std::vector<Task> tasks;
  size_t task = 0;
  double task_time = 0;  // s in the current task
  int stage = 0;         // sub-stage of kSit / kBend (approach, act, rise, step off)

  // route to the current target
  std::vector<FloorPoint> path;
  size_t path_index = 0;
  FloorPoint path_target;
  bool has_path = false;
  double last_plan_time = -1e9;

  // sitting / bending
  int seat = -1;
  std::optional<FreeZone> zone;  // the seat's surroundings, free for this agent
  FloorPoint act_from;           // position when the action began
  double act_from_yaw = 0;
  bool immovable = false;        // sitting / bending: others cannot push it

  // dynamics of the current substep
  double ax = 0, ay = 0;
  double walk_distance = 0;
};

// ---------------------------------------------------------------------------------------------
// construction

SocialForceModel::SocialForceModel(const CrowdSpec& spec, const scenes::SceneDescription& scene,
                                   uint64_t seed, const SocialForceConfig& config)
    : config_(config),
      scene_(scene),
      nav_(scene, config.nav_cell_size, config.nav_clearance),
      neighbours_(scene.bounds.min_x - 2, scene.bounds.min_y - 2, scene.bounds.max_x + 2,
                  scene.bounds.max_y + 2, config.agent_cutoff),
      contact_grid_(scene.bounds.min_x - 2, scene.bounds.min_y - 2, scene.bounds.max_x + 2,
                    scene.bounds.max_y + 2, std::max(2 * config.body_radius, 0.1)),
      seed_(seed) {
  config_.Validate();
  // obstacles near each 1 m cell (within the cut-off plus the cell's half diagonal)
  obstacle_grid_min_x_ = scene.bounds.min_x - 2;
  obstacle_grid_min_y_ = scene.bounds.min_y - 2;
  obstacle_grid_width_ =
      static_cast<int>(std::ceil((scene.bounds.max_x + 2 - obstacle_grid_min_x_) / kObstacleCell));
  obstacle_grid_height_ =
      static_cast<int>(std::ceil((scene.bounds.max_y + 2 - obstacle_grid_min_y_) / kObstacleCell));
  obstacle_cells_.resize(static_cast<size_t>(obstacle_grid_width_) * obstacle_grid_height_);
  const double reach = config_.obstacle_cutoff + config_.body_radius + kObstacleCell * std::sqrt(0.5);
  for (int cy = 0; cy < obstacle_grid_height_; ++cy) {
    for (int cx = 0; cx < obstacle_grid_width_; ++cx) {
      const double x = obstacle_grid_min_x_ + (cx + 0.5) * kObstacleCell;
      const double y = obstacle_grid_min_y_ + (cy + 0.5) * kObstacleCell;
      for (size_t o = 0; o < scene.obstacles.size(); ++o) {
        if (DistanceToFootprint(scene.obstacles[o], x, y) <= reach) {
          obstacle_cells_[cy * obstacle_grid_width_ + cx].push_back(static_cast<int>(o));
        }
      }
    }
  }
  seat_owner_.assign(scene.seats.size(), -1);
  BuildAgents(spec);
  for (size_t i = 0; i < agents_.size(); ++i) {
    if (agents_[i].enter_time <= 0.0) Spawn(static_cast<int>(i));
  }
}

SocialForceModel::~SocialForceModel() = default;

void SocialForceModel::BuildAgents(const CrowdSpec& spec) {
  std::mt19937_64 speed_rng(seed_ ^ 0xC0FFEE5EEDULL);
  std::normal_distribution<double> speed(config_.desired_speed_mean, config_.desired_speed_std);
  int total = 0;
  for (size_t g = 0; g < spec.groups.size(); ++g) {
    const PeopleGroupSpec& p = spec.groups[g];
    // check the group's script against the scene
    if (p.count < 1) throw InputError(Field(g, "count") + ": must be >= 1, got " + std::to_string(p.count));
    if (!p.spawn_region && !p.spawn_point) {
      throw InputError(Field(g, "spawn") + ": needs spawn_region or spawn_point");
    }
    if (p.spawn_region && p.spawn_point) {
      throw InputError(Field(g, "spawn") + ": give spawn_region or spawn_point, not both");
    }
    try {
      if (p.spawn_region) scenes::FindRegion(scene_, *p.spawn_region);
    } catch (const InputError& e) {
      throw InputError(Field(g, "spawn_region") + ": " + e.what());
    }
    try {
      if (p.goal_region) scenes::FindRegion(scene_, *p.goal_region);
    } catch (const InputError& e) {
      throw InputError(Field(g, "goal_region") + ": " + e.what());
    }
    if (p.behaviour == Behaviour::kSit && scene_.seats.empty()) {
      throw InputError(Field(g, "behaviour") + ": sit needs seats, scene \"" + scene_.name +
                       "\" has none");
    }
    if (p.start_time < 0 || p.spawn_interval < 0) {
      throw InputError(Field(g, p.start_time < 0 ? "start_time" : "spawn_interval") +
                       ": must be >= 0");
    }
    if (p.speed && !(*p.speed > 0)) {
      throw InputError(Field(g, "speed") + ": must be > 0, got " + std::to_string(*p.speed));
    }
    if (!(p.action_duration > 0)) {
      throw InputError(Field(g, "action_duration") + ": must be > 0, got " +
                       std::to_string(p.action_duration));
    }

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
      group.converse_radius = std::max(0.6, p.count * 0.8 / (2 * kPi));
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
  for (int attempt = 0; attempt < 40; ++attempt) {
    const FloorPoint p{ux(rng), uy(rng)};
    if (!nav_.IsFree(p.x, p.y)) continue;
    double clearance = 1e9;
    if (avoid_people) {
      for (size_t j = 0; j < agents_.size(); ++j) {
        if (!states_[j].present) continue;
        clearance = std::min(clearance, std::hypot(states_[j].x - p.x, states_[j].y - p.y));
      }
    }
    if (clearance >= 2 * config_.body_radius + 0.1) return p;
    if (clearance > best_clearance) {
      best_clearance = clearance;
      best = p;
    }
  }
  return best;
}

void SocialForceModel::Spawn(int index) {
  Agent& a = agents_[index];
  AgentState& s = states_[index];
  Group& group = groups_[a.group];
  const PeopleGroupSpec& p = a.spec;
  a.spawned = true;
  s.present = true;

  // the group's shared targets, drawn when its first member enters
  if (p.goal_region && group.together && !group.shared_goal) {
    group.shared_goal = SampleInRegion(scenes::FindRegion(scene_, *p.goal_region), group.rng, false);
  }
  if (p.behaviour == Behaviour::kConverse && !group.converse_centre) {
    if (group.shared_goal) group.converse_centre = group.shared_goal;
    else if (!p.waypoints.empty()) group.converse_centre = p.waypoints.back();
    else if (p.spawn_point) group.converse_centre = p.spawn_point;
    else {
      const scenes::Region& r = scenes::FindRegion(scene_, *p.spawn_region);
      group.converse_centre = FloorPoint{0.5 * (r.min_x + r.max_x), 0.5 * (r.min_y + r.max_y)};
    }
  }
  std::optional<FloorPoint> slot;
  if (p.behaviour == Behaviour::kConverse) {
    const double angle = group.converse_phase + 2 * kPi * a.member / p.count;
    slot = FloorPoint{group.converse_centre->x + group.converse_radius * std::cos(angle),
                      group.converse_centre->y + group.converse_radius * std::sin(angle)};
  }

  // where it appears
  FloorPoint start;
  const bool converse_in_place = slot && p.waypoints.empty() && !p.goal_region;
  if (converse_in_place) {
    start = *slot;
  } else if (p.spawn_point) {
    start = *p.spawn_point;
    for (int k = 0; k < 13; ++k) {
      const FloorPoint off = RingOffset(k, 2 * config_.body_radius + 0.1);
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
  a.spawn_point = start;
  s.x = start.x;
  s.y = start.y;
  s.vx = s.vy = 0;
  s.pose = PoseState::kStand;
  s.pose_time = 0;
  s.gait_phase = std::uniform_real_distribution<double>(0, 2 * kPi)(a.rng);

  // the script: waypoints, then the goal, then the behaviour's terminal tasks
  auto go = [&](const FloorPoint& point, bool stop) {
    Task t;
    t.kind = Task::Kind::kGoTo;
    t.point = point;
    t.stop = stop;
    a.tasks.push_back(t);
  };
  for (const FloorPoint& w : p.waypoints) go(w, false);
  if (p.goal_region && !p.loop) {
    FloorPoint goal = group.shared_goal ? *group.shared_goal
                                        : SampleInRegion(scenes::FindRegion(scene_, *p.goal_region), a.rng, false);
    if (group.shared_goal && p.behaviour != Behaviour::kConverse) {
      // members of a group spread around the shared goal
      const FloorPoint off = RingOffset(a.member, 0.7);
      const FloorPoint spread{goal.x + off.x, goal.y + off.y};
      goal = nav_.IsFree(spread.x, spread.y) ? spread : goal;
    }
    go(goal, false);
  }
  const bool stops = p.behaviour == Behaviour::kWalk ? !(p.leave_at_end || p.loop)
                                                     : p.behaviour != Behaviour::kSit;
  if (!a.tasks.empty() && a.tasks.back().kind == Task::Kind::kGoTo) a.tasks.back().stop = stops;
  Task terminal;
  const FloorPoint last = a.tasks.empty() ? start : a.tasks.back().point;
  auto leave_or_hold = [&]() {
    if (p.leave_at_end) {
      go(start, false);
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
      if (!converse_in_place) go(*slot, true);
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

// ---------------------------------------------------------------------------------------------
// stepping

void SocialForceModel::Step(double dt, const RobotFloorState& robot) {
  LDT_CHECK(dt > 0, "crowd step dt " << dt);
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / config_.max_substep - 1e-9)));
  const double h = dt / substeps;
  std::vector<double> x0(agents_.size()), y0(agents_.size());
  for (size_t i = 0; i < agents_.size(); ++i) {
    x0[i] = states_[i].x;
    y0[i] = states_[i].y;
  }
  for (int k = 0; k < substeps; ++k) Substep(h, robot);
  // reported velocity: the displacement over the frame
  for (size_t i = 0; i < agents_.size(); ++i) {
    AgentState& s = states_[i];
    if (!s.present) continue;
    s.vx = (s.x - x0[i]) / dt;
    s.vy = (s.y - y0[i]) / dt;
    agents_[i].walk_distance = std::hypot(s.x - x0[i], s.y - y0[i]);
  }
  time_ += dt;
  UpdateTasks(dt, robot);
  for (size_t i = 0; i < agents_.size(); ++i) {
    if (states_[i].present) UpdatePose(static_cast<int>(i), dt);
  }
  // enter the agents whose time has come
  for (size_t i = 0; i < agents_.size(); ++i) {
    if (!agents_[i].spawned && agents_[i].enter_time <= time_ + 1e-9) Spawn(static_cast<int>(i));
  }
}

bool SocialForceModel::ObstacleIgnored(const Agent& agent, int obstacle) const {
  if (!agent.zone) return false;
  const scenes::Footprint& f = scene_.obstacles[obstacle];
  if (f.kind == "wall") return false;
  // the seat's chair and whatever furniture touches the seat (the table in front of it)
  return DistanceToFootprint(f, agent.zone->x, agent.zone->y) < 0.45;
}

void SocialForceModel::Substep(double h, const RobotFloorState& robot) {
  const double r = config_.body_radius;
  active_.clear();
  for (size_t i = 0; i < agents_.size(); ++i) {
    if (!states_[i].present) continue;
    active_.push_back(static_cast<int>(i));
    xs_[i] = states_[i].x;
    ys_[i] = states_[i].y;
  }
  neighbours_.Build(xs_, ys_, active_);

  // forces (per unit mass) on every movable agent
  for (int i : active_) {
    Agent& a = agents_[i];
    AgentState& s = states_[i];
    a.ax = a.ay = 0;
    if (a.immovable) continue;
    double dvx, dvy;
    DesiredVelocity(i, robot, &dvx, &dvy);
    a.ax = (dvx - s.vx) / config_.relaxation_time;
    a.ay = (dvy - s.vy) / config_.relaxation_time;
    const double speed = std::hypot(s.vx, s.vy);
    // heading for the anisotropy: the velocity, else the desired velocity, else the yaw
    double ex = std::cos(s.yaw), ey = std::sin(s.yaw);
    if (speed > 0.05) {
      ex = s.vx / speed;
      ey = s.vy / speed;
    } else if (std::hypot(dvx, dvy) > 0.05) {
      const double n = std::hypot(dvx, dvy);
      ex = dvx / n;
      ey = dvy / n;
    }
    auto repel = [&](double ox, double oy, double radii) {
      const double dx = s.x - ox, dy = s.y - oy;
      const double d = std::hypot(dx, dy);
      if (d > config_.agent_cutoff || d < 1e-9) return;
      const double nx = dx / d, ny = dy / d;
      const double cos_phi = -(nx * ex + ny * ey);  // the other one ahead: cos_phi = 1
      const double w = config_.anisotropy + (1 - config_.anisotropy) * 0.5 * (1 + cos_phi);
      const double f = config_.agent_strength * std::exp((radii - d) / config_.agent_range) * w;
      a.ax += f * nx;
      a.ay += f * ny;
    };
    // other people
    neighbours_.ForEachNear(s.x, s.y, [&](int j) {
      if (j != i) repel(states_[j].x, states_[j].y, 2 * r);
    });
    // the robot
    repel(robot.x, robot.y, r + robot.radius);
    // walls and furniture near the agent's cell
    const int cx = std::clamp(static_cast<int>((s.x - obstacle_grid_min_x_) / kObstacleCell), 0,
                              obstacle_grid_width_ - 1);
    const int cy = std::clamp(static_cast<int>((s.y - obstacle_grid_min_y_) / kObstacleCell), 0,
                              obstacle_grid_height_ - 1);
    for (int o : obstacle_cells_[cy * obstacle_grid_width_ + cx]) {
      if (ObstacleIgnored(a, o)) continue;
      const scenes::Footprint& f = scene_.obstacles[o];
      const double d = SignedDistanceToFootprint(f, s.x, s.y);
      if (d > config_.obstacle_cutoff) continue;
      double nx, ny;
      FootprintOutwardNormal(f, s.x, s.y, &nx, &ny);
      const double mag =
          config_.obstacle_strength * std::exp((config_.body_radius - std::max(d, 0.0)) / config_.obstacle_range);
      a.ax += mag * nx;
      a.ay += mag * ny;
    }
    // walk-together groups (Moussaid et al. 2010): gaze, attraction to the centre, spacing
    const Group& group = groups_[a.group];
    const Task* task = a.task < a.tasks.size() ? &a.tasks[a.task] : nullptr;
    if (group.together && a.spec.walk_together && task && task->kind == Task::Kind::kGoTo) {
      double cx_sum = 0, cy_sum = 0;
      int n = 0;
      for (int m : group.members) {
        if (m == i || !states_[m].present || agents_[m].gone) continue;
        cx_sum += states_[m].x;
        cy_sum += states_[m].y;
        ++n;
      }
      if (n > 0) {
        const double gx = cx_sum / n - s.x, gy = cy_sum / n - s.y;
        const double gd = std::hypot(gx, gy);
        if (speed > 0.05 && gd > 1e-6) {
          const double alpha = std::acos(std::clamp((gx * ex + gy * ey) / gd, -1.0, 1.0));
          const double excess = alpha - config_.group_vision_half_angle;
          if (excess > 0) {
            a.ax -= config_.group_gaze_strength * excess * s.vx;
            a.ay -= config_.group_gaze_strength * excess * s.vy;
          }
        }
        if (gd > 0.5 * n && gd > 1e-6) {
          a.ax += config_.group_attraction_strength * gx / gd;
          a.ay += config_.group_attraction_strength * gy / gd;
        }
        for (int m : group.members) {
          if (m == i || !states_[m].present) continue;
          const double dx = s.x - states_[m].x, dy = s.y - states_[m].y;
          const double d = std::hypot(dx, dy);
          if (d < 2 * r + 0.15 && d > 1e-9) {
            a.ax += config_.group_repulsion_strength * dx / d;
            a.ay += config_.group_repulsion_strength * dy / d;
          }
        }
      }
    }
  }

  // semi-implicit Euler with the speed cap
  for (int i : active_) {
    Agent& a = agents_[i];
    AgentState& s = states_[i];
    if (a.immovable) continue;
    s.vx += a.ax * h;
    s.vy += a.ay * h;
    const double vmax = config_.max_speed_factor * a.desired_speed;
    const double v = std::hypot(s.vx, s.vy);
    if (v > vmax) {
      s.vx *= vmax / v;
      s.vy *= vmax / v;
    }
    s.x += s.vx * h;
    s.y += s.vy * h;
  }
  ProjectContacts(robot);
}

void SocialForceModel::ProjectContacts(const RobotFloorState& robot) {
  const double r = config_.body_radius;
  const double min_gap = 2 * r - config_.overlap_tolerance;
  for (int iteration = 0; iteration < config_.projection_iterations; ++iteration) {
    for (int i : active_) {
      xs_[i] = states_[i].x;
      ys_[i] = states_[i].y;
    }
    contact_grid_.Build(xs_, ys_, active_);
    // people: split the overlap (an immovable one does not move)
    for (int i : active_) {
      contact_grid_.ForEachNear(xs_[i], ys_[i], [&](int j) {
        if (j <= i) return;
        AgentState& si = states_[i];
        AgentState& sj = states_[j];
        const double dx = sj.x - si.x, dy = sj.y - si.y;
        double d = std::hypot(dx, dy);
        if (d >= min_gap) return;
        double nx = 1, ny = 0;
        if (d > 1e-9) {
          nx = dx / d;
          ny = dy / d;
        } else {
          d = 0;
          const double angle = 0.618 * (i + 7 * j);  // deterministic split of coincident agents
          nx = std::cos(angle);
          ny = std::sin(angle);
        }
        const double push = min_gap - d;
        const bool mi = !agents_[i].immovable, mj = !agents_[j].immovable;
        if (!mi && !mj) return;
        const double wi = mi ? (mj ? 0.5 : 1.0) : 0.0;
        const double wj = mj ? (mi ? 0.5 : 1.0) : 0.0;
        si.x -= wi * push * nx;
        si.y -= wi * push * ny;
        sj.x += wj * push * nx;
        sj.y += wj * push * ny;
      });
    }
    // walls, furniture and the robot push people out
    for (int i : active_) {
      Agent& a = agents_[i];
      AgentState& s = states_[i];
      if (a.immovable) continue;
      const int cx = std::clamp(static_cast<int>((s.x - obstacle_grid_min_x_) / kObstacleCell), 0,
                                obstacle_grid_width_ - 1);
      const int cy = std::clamp(static_cast<int>((s.y - obstacle_grid_min_y_) / kObstacleCell), 0,
                                obstacle_grid_height_ - 1);
      for (int o : obstacle_cells_[cy * obstacle_grid_width_ + cx]) {
        if (ObstacleIgnored(a, o)) continue;
        const scenes::Footprint& f = scene_.obstacles[o];
        const double d = SignedDistanceToFootprint(f, s.x, s.y);
        if (d >= r) continue;
        double nx, ny;
        FootprintOutwardNormal(f, s.x, s.y, &nx, &ny);
        s.x += (r - d) * nx;
        s.y += (r - d) * ny;
      }
      const double dx = s.x - robot.x, dy = s.y - robot.y;
      const double d = std::hypot(dx, dy);
      const double need = r + robot.radius;
      if (d < need && d > 1e-9) {
        s.x += (need - d) * dx / d;
        s.y += (need - d) * dy / d;
      }
    }
  }
}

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
      lost = !nav_.LineOfSight(FloorPoint{s.x + t * (corner.x - s.x), s.y + t * (corner.y - s.y)}, corner, zone);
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
    if (nav_.LineOfSight(FloorPoint{s.x + t * (next.x - s.x), s.y + t * (next.y - s.y)}, next, zone)) {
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
    if (d < 0.1) return;
    const double speed = std::min(0.6, 1.0 * d);
    *vx = speed * dx / d;
    *vy = speed * dy / d;
  };
  switch (t.kind) {
    case Task::Kind::kGoTo:
      SteerAlongPath(index, t.point, t.stop, vx, vy);
      break;
    case Task::Kind::kSit:
      if (a.stage == 0 && a.seat >= 0) {
        const scenes::Seat& seat = scene_.seats[a.seat];
        SteerAlongPath(index, FloorPoint{seat.x, seat.y}, true, vx, vy);
      } else if (a.stage == 3 && a.seat >= 0) {
        const scenes::Seat& seat = scene_.seats[a.seat];
        SteerAlongPath(index, FloorPoint{seat.x - 0.65 * std::cos(seat.yaw), seat.y - 0.65 * std::sin(seat.yaw)},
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
        const double speed = std::min(config_.max_speed_factor * a.desired_speed,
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

double SocialForceModel::FacingNearestObstacle(double x, double y, double fallback, bool toward) const {
  double best_d = 1.5;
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

void SocialForceModel::UpdateTasks(double dt, const RobotFloorState& robot) {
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
        case Task::Kind::kGoTo: {
          const double d = std::hypot(t.point.x - s.x, t.point.y - s.y);
          const bool last = a.task + 1 < a.tasks.size() && a.tasks[a.task + 1].kind == Task::Kind::kLeave;
          const double tolerance = (t.stop || last) ? config_.goal_tolerance : config_.waypoint_tolerance;
          const double group_slack = (a.spec.walk_together && !t.stop) ? 0.3 : 0.0;
          done = d < tolerance + group_slack || (t.stop && d < 2 * config_.goal_tolerance && a.task_time > 30);
          break;
        }
        case Task::Kind::kSit: {
          if (a.stage == 0) {
            if (a.seat < 0) {
              a.seat = NearestFreeSeat(s.x, s.y);
              if (a.seat < 0) {
                // no free seat: wait standing here
                done = true;
                break;
              }
              seat_owner_[a.seat] = static_cast<int>(i);
              const scenes::Seat& seat = scene_.seats[a.seat];
              a.zone = FreeZone{seat.x, seat.y, 0.6};
            }
            const scenes::Seat& seat = scene_.seats[a.seat];
            if (std::hypot(seat.x - s.x, seat.y - s.y) < 0.35) {
              a.stage = 1;
              a.task_time = 0;
              a.act_from = FloorPoint{s.x, s.y};
              a.act_from_yaw = s.yaw;
              a.immovable = true;
              s.vx = s.vy = 0;
            }
          } else if (a.stage == 1) {
            // slide onto the seat and turn to its facing over sit_down_time, then sit
            const scenes::Seat& seat = scene_.seats[a.seat];
            const double u = std::min(1.0, a.task_time / config_.sit_down_time);
            const double w = u * u * (3 - 2 * u);
            s.x = a.act_from.x + w * (seat.x - a.act_from.x);
            s.y = a.act_from.y + w * (seat.y - a.act_from.y);
            s.seat_height = seat.height;
            if (a.task_time >= t.duration) {
              a.stage = 2;
              a.task_time = 0;
            }
          } else if (a.stage == 2) {
            if (a.task_time >= config_.stand_up_time) {
              a.stage = 3;
              a.task_time = 0;
              a.immovable = false;
            }
          } else {
            const scenes::Seat& seat = scene_.seats[a.seat];
            const FloorPoint off{seat.x - 0.65 * std::cos(seat.yaw), seat.y - 0.65 * std::sin(seat.yaw)};
            if (std::hypot(off.x - s.x, off.y - s.y) < config_.goal_tolerance + 0.1 || a.task_time > 5.0) {
              seat_owner_[a.seat] = -1;
              a.zone.reset();
              a.seat = -1;
              done = true;
            }
          }
          break;
        }
        case Task::Kind::kBend:
          if (a.stage == 0) {
            a.stage = 1;
            a.task_time = 0;
            a.immovable = true;
            s.vx = s.vy = 0;
          } else if (a.stage == 1 && a.task_time >= t.duration) {
            a.stage = 2;
            a.task_time = 0;
          } else if (a.stage == 2 && a.task_time >= config_.stand_up_time) {
            a.immovable = false;
            done = true;
          }
          break;
        case Task::Kind::kLeave:
          s.present = false;
          a.gone = true;
          s.vx = s.vy = 0;
          break;
        case Task::Kind::kLoop:
          a.task = 0;
          a.task_time = 0;
          a.stage = 0;
          continue;
        case Task::Kind::kHold:
        case Task::Kind::kPresent:
        case Task::Kind::kFollow:
          break;
      }
      if (!done) break;
      ++a.task;
      a.task_time = 0;
      a.stage = 0;
      if (a.task < a.tasks.size() && a.tasks[a.task].here) a.tasks[a.task].point = FloorPoint{s.x, s.y};
    }
    (void)robot;
  }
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
  if (t) {
    switch (t->kind) {
      case Task::Kind::kSit:
        if (a.stage == 1) {
          pose = PoseState::kSit;
          target_yaw = scene_.seats[a.seat].yaw;
        } else if (a.stage == 2) {
          pose = PoseState::kStand;
          target_yaw = scene_.seats[a.seat].yaw;
        }
        break;
      case Task::Kind::kBend:
        if (a.stage == 1) {
          pose = PoseState::kBend;
          target_yaw = FacingNearestObstacle(s.x, s.y, s.yaw, true);
        } else {
          pose = PoseState::kStand;
        }
        break;
      case Task::Kind::kHold:
        if (speed < config_.walk_speed_on && t->face) {
          target_yaw = std::atan2(t->face->y - s.y, t->face->x - s.x);
          // conversation: members take turns speaking with a gesture
          const Group& group = groups_[a.group];
          const int n = static_cast<int>(group.members.size());
          const int speaker = static_cast<int>(std::floor(time_ / config_.converse_turn_time)) % std::max(1, n);
          if (n > 1 && speaker == a.member && pose != PoseState::kWalk) pose = PoseState::kGesture;
        }
        break;
      case Task::Kind::kPresent:
        if (speed < config_.walk_speed_on) {
          const double cycle = t->duration + config_.present_pause_time;
          const double phase = std::fmod(a.task_time, cycle);
          const double audience = FacingNearestObstacle(s.x, s.y, s.yaw, false);
          if (phase < t->duration) {
            pose = PoseState::kGesture;
            target_yaw = WrapAngle(audience + 0.9);  // half turned toward the poster
          } else {
            pose = PoseState::kStand;
            target_yaw = audience;
          }
        }
        break;
      default:
        break;
    }
  }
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
  const double cycle = std::clamp(config_.gait_cycle_nominal * std::sqrt(speed / 1.34), config_.gait_cycle_min,
                                  config_.gait_cycle_max);
  s.gait_cycle_length = cycle;
  if (!a.immovable) s.gait_phase = std::fmod(s.gait_phase + 2 * kPi * a.walk_distance / cycle, 2 * kPi);
}

std::unique_ptr<CrowdModel> MakeCrowdModel(const CrowdSpec& spec, const scenes::SceneDescription& scene,
                                           uint64_t seed) {
  return std::make_unique<SocialForceModel>(spec, scene, seed);
}

}  // namespace ldt::sim
