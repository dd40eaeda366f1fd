#pragma once
// The social force crowd model. The force model is in social_force.cpp, agents and their
// spawning in agent_spawn.cpp, the running scripts (tasks, postures, steering) in agent_script.cpp,
// their shared state in agent_script.h.
//
// Each agent i accelerates toward its desired velocity and is pushed by its neighbours, the
// obstacles and its social group (units: m, s, accelerations in m/s^2, i.e. forces per unit mass):
//   dv_i/dt = (v0_i e_i - v_i) / tau                                  driving (Helbing & Molnar
//   1995)
//           + sum_j A exp((r_i + r_j - d_ij) / B) n_ji w(phi_ij)       other people and the robot
//           + sum_W A_W exp((r_i - d_iW) / B_W) n_Wi                   walls and furniture
//           + f_gaze + f_attraction + f_repulsion                     groups (Moussaid et al. 2010)
// with w(phi) = lambda + (1 - lambda) (1 + cos phi) / 2 (anisotropy, Helbing et al. 2000: people
// react less to what is behind them). The agent term is the circular specification of Helbing,
// Farkas & Vicsek (2000) with Helbing & Molnar's strength and range (V0 = 2.1 m^2/s^2 -> A, sigma =
// 0.3 m -> B); the obstacle term is Helbing, Farkas & Vicsek's wall force (A = 2000 N, B = 0.08 m
// for an 80 kg person: A_W = 25 m/s^2, B_W = 0.08 m) with d_iW from the person's centre to the
// nearest point of each footprint rectangle. (Helbing & Molnar's U0 = 10 m^2/s^2, R = 0.2 m reaches
// so far that people stall in the 1.2 m gaps between furniture.) Desired speeds follow N(1.34,
// 0.26) m/s (Helbing & Molnar; Moussaid et al. 2009), clamped; speeds are capped at 1.3 v0. Body
// contact is resolved by position projection (overlaps above a tolerance are pushed apart) instead
// of stiff contact forces, so fixed steps stay stable. Routes around furniture come from an A* grid
// (NavGrid); neighbours from a uniform grid (NeighbourGrid), near-linear in crowd size.
//
// Gait: gait_phase advances by 2 pi * distance / L with the cycle length L = L0 sqrt(v / 1.34 m/s),
// clamped to [gait_cycle_min, gait_cycle_max] (L0 = 1.4 m: about 1.9 steps/s at 1.34 m/s), so a
// walk cycle driven by (gait_phase, gait_cycle_length) never slides its feet.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "common/config_fields.h"
#include "scenes/scene.h"
#include "sim/crowd/crowd_model.h"
#include "sim/crowd/crowd_spec.h"
#include "sim/crowd/nav_grid.h"
#include "sim/crowd/neighbour_grid.h"

namespace ldt::sim {

/// Parameters of the social force model and its scripted behaviours (defaults cited above).
struct SocialForceConfig {
  // desired speed ~ N(mean, std), clamped to [min, max]
  double desired_speed_mean = 1.34;  // m/s
  double desired_speed_std = 0.26;   // m/s
  double desired_speed_min = 0.5;    // m/s
  double desired_speed_max = 2.0;    // m/s
  double relaxation_time = 0.5;      // s, tau
  double body_radius = 0.3;          // m
  double max_speed_factor = 1.3;     // |v| <= factor * v0
  // people and the robot
  double agent_strength = 2.1;  // m/s^2, A
  double agent_range = 0.3;     // m, B
  double anisotropy = 0.5;      // lambda in [0, 1]
  double agent_cutoff = 2.0;    // m, interactions beyond are ignored (neighbour grid cell)
  // walls and furniture
  double obstacle_strength = 25.0;  // m/s^2, A_W
  double obstacle_range = 0.08;     // m, B_W
  double obstacle_cutoff = 1.0;     // m
  // walk-together groups (Moussaid et al. 2010)
  double group_gaze_strength = 0.5;         // m/s^2 per rad, beta1 (Moussaid et al. use 4, which
                                            // brakes a group of 4 in a 2.8 m corridor to 0.5 m/s;
                                            // 0.5 gives ~0.75 v0, near their measured group speeds)
  double group_attraction_strength = 3.0;   // m/s^2, beta2
  double group_repulsion_strength = 1.0;    // m/s^2, beta3
  double group_vision_half_angle = 1.5708;  // rad, half the field of view kept on the group
  // contact projection and integration
  double overlap_tolerance = 0.05;  // m, centres kept at least 2 r - tolerance apart
  int projection_iterations = 3;
  double max_substep = 0.02;  // s
  // navigation
  double nav_cell_size = 0.2;       // m
  double nav_clearance = 0.33;      // m, cells closer than this to an obstacle are blocked
  double waypoint_tolerance = 0.5;  // m, an intermediate point counts as passed
  double goal_tolerance = 0.3;      // m, a final point counts as reached
  double arrival_slowdown = 1.0;    // m, speed ramps down over this distance before a stop
  double replan_interval = 1.0;     // s, earliest re-planning after losing sight of the route
  // poses and motion details
  double walk_speed_on = 0.25;      // m/s, stand -> walk above
  double walk_speed_off = 0.1;      // m/s, walk -> stand below
  double yaw_time_constant = 0.25;  // s, first-order turn toward the target heading
  double max_yaw_rate = 4.0;        // rad/s
  double gait_cycle_nominal = 1.4;  // m per gait cycle at 1.34 m/s
  double gait_cycle_min = 0.9;      // m
  double gait_cycle_max = 1.8;      // m
  double sit_down_time = 1.0;       // s, moving from the seat approach onto the seat
  double stand_up_time = 1.0;       // s, standing at the seat / spot before walking on
  double present_pause_time = 2.0;  // s between a presenter's gesture bouts
  double converse_turn_time = 4.0;  // s each speaker of a conversation gestures
  double follow_distance = 1.2;     // m behind the robot (first row)
  double follow_spacing = 0.8;      // m between followers in the formation

  /// Every field with its accepted range and meaning (common/config_fields.h).
  template <class Visitor>
  void VisitFields(Visitor& v) {
    v("desired_speed_mean", &desired_speed_mean, Above(0), "m/s, mean of the desired speed");
    v("desired_speed_std", &desired_speed_std, AtLeast(0), "m/s, its standard deviation");
    v("desired_speed_min", &desired_speed_min, Above(0), "m/s, the desired speed's lower clamp");
    v("desired_speed_max", &desired_speed_max, Above(0),
      "m/s, its upper clamp (>= desired_speed_min)");
    v("relaxation_time", &relaxation_time, Above(0), "s, tau");
    v("body_radius", &body_radius, Above(0), "m");
    v("max_speed_factor", &max_speed_factor, AtLeast(1), "|v| <= factor * v0");
    v("agent_strength", &agent_strength, AtLeast(0), "m/s^2, A (people and the robot)");
    v("agent_range", &agent_range, Above(0), "m, B");
    v("anisotropy", &anisotropy, Closed(0, 1), "lambda");
    v("agent_cutoff", &agent_cutoff, Above(0), "m, interactions beyond are ignored");
    v("obstacle_strength", &obstacle_strength, AtLeast(0), "m/s^2, A_W (walls and furniture)");
    v("obstacle_range", &obstacle_range, Above(0), "m, B_W");
    v("obstacle_cutoff", &obstacle_cutoff, Above(0), "m");
    v("group_gaze_strength", &group_gaze_strength, AtLeast(0), "m/s^2 per rad, beta1");
    v("group_attraction_strength", &group_attraction_strength, AtLeast(0), "m/s^2, beta2");
    v("group_repulsion_strength", &group_repulsion_strength, AtLeast(0), "m/s^2, beta3");
    v("group_vision_half_angle", &group_vision_half_angle, Above(0),
      "rad, half the field of view kept on the group");
    v("overlap_tolerance", &overlap_tolerance, AtLeast(0),
      "m, centres kept at least 2 r - tolerance apart");
    v("projection_iterations", &projection_iterations, AtLeast(0), "contact projection passes");
    v("max_substep", &max_substep, Above(0), "s, integration substep");
    v("nav_cell_size", &nav_cell_size, Above(0), "m");
    v("nav_clearance", &nav_clearance, AtLeast(0), "m, cells closer to an obstacle are blocked");
    v("waypoint_tolerance", &waypoint_tolerance, Above(0), "m, an intermediate point is passed");
    v("goal_tolerance", &goal_tolerance, Above(0), "m, a final point is reached");
    v("arrival_slowdown", &arrival_slowdown, Above(0), "m, speed ramps down before a stop");
    v("replan_interval", &replan_interval, AtLeast(0), "s, earliest re-planning");
    v("walk_speed_on", &walk_speed_on, Above(0), "m/s, stand -> walk above");
    v("walk_speed_off", &walk_speed_off, AtLeast(0), "m/s, walk -> stand below (<= walk_speed_on)");
    v("yaw_time_constant", &yaw_time_constant, Above(0), "s, first-order turn");
    v("max_yaw_rate", &max_yaw_rate, Above(0), "rad/s");
    v("gait_cycle_nominal", &gait_cycle_nominal, Above(0), "m per gait cycle at 1.34 m/s");
    v("gait_cycle_min", &gait_cycle_min, Above(0), "m");
    v("gait_cycle_max", &gait_cycle_max, Above(0), "m (>= gait_cycle_min)");
    v("sit_down_time", &sit_down_time, Above(0), "s");
    v("stand_up_time", &stand_up_time, Above(0), "s");
    v("present_pause_time", &present_pause_time, AtLeast(0), "s between gesture bouts");
    v("converse_turn_time", &converse_turn_time, Above(0), "s each speaker gestures");
    v("follow_distance", &follow_distance, Above(0), "m behind the robot (first row)");
    v("follow_spacing", &follow_spacing, Above(0), "m between followers");
  }

  /// Throws ldt::InputError naming the field ("social_force.relaxation_time: must be > 0, got -1")
  /// when a value is out of its range (VisitFields) or two fields disagree.
  void Validate() const;
};

/// The social force crowd model (see the file comment); one instance per run.
class SocialForceModel : public CrowdModel {
 public:
  /// Checks `spec` against `scene` (throws ldt::InputError naming "people[k].field") and
  /// schedules its agents; agents whose start time is 0 are present at once.
  SocialForceModel(const CrowdSpec& spec, const scenes::SceneDescription& scene, uint64_t seed,
                   const SocialForceConfig& config = SocialForceConfig{});
  ~SocialForceModel() override;

  void Step(double dt, const RobotFloorState& robot) override;
  const std::vector<AgentState>& Agents() const override { return states_; }

  /// Simulated time (s) of the current states.
  double Time() const { return time_; }
  const SocialForceConfig& Config() const { return config_; }

 private:
  struct Agent;
  struct Task;
  struct Group;

  // the agents and their spawning (agent_spawn.cpp)
  void CheckGroupSpec(size_t g, const PeopleGroupSpec& p) const;
  void BuildAgents(const CrowdSpec& spec);
  void Spawn(int index);
  std::optional<FloorPoint> GroupTargets(int index);
  FloorPoint StartPoint(int index);
  void BuildScript(int index, const FloorPoint& start, const std::optional<FloorPoint>& slot,
                   bool converse_in_place);
  void AppendTerminalTasks(int index, const FloorPoint& start, const FloorPoint& last,
                           const std::optional<FloorPoint>& slot, bool converse_in_place);
  FloorPoint SampleInRegion(const scenes::Region& region, std::mt19937_64& rng,
                            bool avoid_people) const;

  // the running scripts (agent_script.cpp)
  void UpdateTasks(double dt);
  bool GoToDone(const Agent& a, const AgentState& s, const Task& t) const;
  bool AdvanceSit(int index, const Task& t);
  bool AdvanceBend(Agent& a, AgentState& s, const Task& t);
  void UpdatePose(int index, double dt);
  void ScriptedPose(int index, const Task& t, double speed, PoseState* pose,
                    double* target_yaw) const;
  void DesiredVelocity(int index, const RobotFloorState& robot, double* vx, double* vy);
  void SteerAlongPath(int index, const FloorPoint& target, bool stop_at_end, double* vx,
                      double* vy);
  int NearestFreeSeat(double x, double y) const;
  double FacingNearestObstacle(double x, double y, double fallback, bool toward) const;

  // the force model (social_force.cpp)
  void Substep(double h, const RobotFloorState& robot);
  void AccumulateForces(int i, const RobotFloorState& robot);
  void AddGroupForces(int i, double speed, double ex, double ey);
  void Integrate(double h);
  void ProjectContacts(const RobotFloorState& robot);
  void SeparatePeople(double min_gap);
  void PushOutOfObstacles(const RobotFloorState& robot);
  /// The obstacles that can reach (x, y): those listed for its cell of the 1 m lookup grid.
  const std::vector<int>& ObstaclesNear(double x, double y) const;
  bool ObstacleIgnored(const Agent& agent, int obstacle) const;

  SocialForceConfig config_;
  scenes::SceneDescription scene_;
  NavGrid nav_;
  NeighbourGrid neighbours_;
  NeighbourGrid contact_grid_;  // cells of one body diameter, for the contact projection
  std::vector<std::vector<int>> obstacle_cells_;  // obstacles near each cell of a 1 m grid
  double obstacle_grid_min_x_ = 0, obstacle_grid_min_y_ = 0;
  int obstacle_grid_width_ = 0, obstacle_grid_height_ = 0;
  uint64_t seed_;
  std::vector<Agent> agents_;
  std::vector<Group> groups_;
  std::vector<AgentState> states_;
  std::vector<int> seat_owner_;  // agent index holding each seat, -1 free
  std::vector<double> xs_, ys_;  // positions for the neighbour grid
  std::vector<int> active_;      // indices of moving agents this substep
  double time_ = 0.0;
};

}  // namespace ldt::sim
