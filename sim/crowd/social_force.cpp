#include "sim/crowd/social_force.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "sim/crowd/agent_script.h"
#include "sim/crowd/floor_geometry.h"

// The force model: construction, the fixed-substep integration of the social forces, and the
// contact projection. The agents' scripts (spawning, tasks, poses, steering) are in
// agent_script.cpp.

namespace ldt::sim {
using namespace crowd_constants;

namespace {

// "social_force.<name>: must be <relation> <other> (<other value>), got <value>" unless
// value >= bound (relation ">=") or value <= bound ("<=")
void CheckFieldOrder(double value, const char* name, const char* relation, double bound,
                     const char* bound_name) {
  const bool ok = relation[0] == '>' ? value >= bound : value <= bound;
  if (!ok) {
    std::ostringstream os;
    os << "social_force." << name << ": must be " << relation << " " << bound_name << " (" << bound
       << "), got " << value;
    throw InputError(os.str());
  }
}

}  // namespace

void SocialForceConfig::Validate() const {
  ValidateFields(*this, "social_force");
  CheckFieldOrder(desired_speed_max, "desired_speed_max", ">=", desired_speed_min,
                  "desired_speed_min");
  CheckFieldOrder(walk_speed_off, "walk_speed_off", "<=", walk_speed_on, "walk_speed_on");
  CheckFieldOrder(gait_cycle_max, "gait_cycle_max", ">=", gait_cycle_min, "gait_cycle_min");
}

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
  const double reach =
      config_.obstacle_cutoff + config_.body_radius + kObstacleCell * std::sqrt(0.5);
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
  UpdateTasks(dt);
  for (size_t i = 0; i < agents_.size(); ++i) {
    if (states_[i].present) UpdatePose(static_cast<int>(i), dt);
  }
  // enter the agents whose time has come
  for (size_t i = 0; i < agents_.size(); ++i) {
    if (!agents_[i].spawned && agents_[i].enter_time <= time_ + 1e-9) Spawn(static_cast<int>(i));
  }
}

const std::vector<int>& SocialForceModel::ObstaclesNear(double x, double y) const {
  const int cx = std::clamp(static_cast<int>((x - obstacle_grid_min_x_) / kObstacleCell), 0,
                            obstacle_grid_width_ - 1);
  const int cy = std::clamp(static_cast<int>((y - obstacle_grid_min_y_) / kObstacleCell), 0,
                            obstacle_grid_height_ - 1);
  return obstacle_cells_[cy * obstacle_grid_width_ + cx];
}

bool SocialForceModel::ObstacleIgnored(const Agent& agent, int obstacle) const {
  if (!agent.zone) return false;
  const scenes::Footprint& f = scene_.obstacles[obstacle];
  if (f.kind == "wall") return false;
  // the seat's chair and whatever furniture touches the seat (the table in front of it)
  return DistanceToFootprint(f, agent.zone->x, agent.zone->y) < kSeatFurnitureReach;
}

void SocialForceModel::Substep(double h, const RobotFloorState& robot) {
  active_.clear();
  for (size_t i = 0; i < agents_.size(); ++i) {
    if (!states_[i].present) continue;
    active_.push_back(static_cast<int>(i));
    xs_[i] = states_[i].x;
    ys_[i] = states_[i].y;
  }
  neighbours_.Build(xs_, ys_, active_);

  // forces (per unit mass) on every movable agent
  for (int i : active_) AccumulateForces(i, robot);
  Integrate(h);
  ProjectContacts(robot);
}

void SocialForceModel::AccumulateForces(int i, const RobotFloorState& robot) {
  const double r = config_.body_radius;
  Agent& a = agents_[i];
  AgentState& s = states_[i];
  a.ax = a.ay = 0;
  if (a.immovable) return;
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
  for (int o : ObstaclesNear(s.x, s.y)) {
    if (ObstacleIgnored(a, o)) continue;
    const scenes::Footprint& f = scene_.obstacles[o];
    const double d = SignedDistanceToFootprint(f, s.x, s.y);
    if (d > config_.obstacle_cutoff) continue;
    double nx, ny;
    FootprintOutwardNormal(f, s.x, s.y, &nx, &ny);
    const double mag = config_.obstacle_strength *
                       std::exp((config_.body_radius - std::max(d, 0.0)) / config_.obstacle_range);
    a.ax += mag * nx;
    a.ay += mag * ny;
  }
  AddGroupForces(i, speed, ex, ey);
}

// walk-together groups (Moussaid et al. 2010): gaze, attraction to the centre, spacing; (ex, ey)
// is the agent's heading, `speed` its speed
void SocialForceModel::AddGroupForces(int i, double speed, double ex, double ey) {
  Agent& a = agents_[i];
  const AgentState& s = states_[i];
  const double r = config_.body_radius;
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

void SocialForceModel::Integrate(double h) {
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
}

void SocialForceModel::ProjectContacts(const RobotFloorState& robot) {
  const double min_gap = 2 * config_.body_radius - config_.overlap_tolerance;
  for (int iteration = 0; iteration < config_.projection_iterations; ++iteration) {
    for (int i : active_) {
      xs_[i] = states_[i].x;
      ys_[i] = states_[i].y;
    }
    contact_grid_.Build(xs_, ys_, active_);
    SeparatePeople(min_gap);
    PushOutOfObstacles(robot);
  }
}

// people closer than min_gap split the overlap (an immovable one does not move)
void SocialForceModel::SeparatePeople(double min_gap) {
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
}

// walls, furniture and the robot push people out
void SocialForceModel::PushOutOfObstacles(const RobotFloorState& robot) {
  const double r = config_.body_radius;
  for (int i : active_) {
    Agent& a = agents_[i];
    AgentState& s = states_[i];
    if (a.immovable) continue;
    for (int o : ObstaclesNear(s.x, s.y)) {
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

std::unique_ptr<CrowdModel> MakeCrowdModel(const CrowdSpec& spec,
                                           const scenes::SceneDescription& scene, uint64_t seed) {
  return std::make_unique<SocialForceModel>(spec, scene, seed);
}

}  // namespace ldt::sim
