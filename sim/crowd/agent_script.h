#pragma once
// Internal to the crowd model (social_force.cpp, agent_script.cpp): the state of one agent and its
// script, its social group, and the named constants of the scripted behaviours. Not part of the
// crowd model's interface.
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "common/math_constants.h"
#include "sim/crowd/social_force.h"

namespace ldt::sim {

namespace crowd_constants {
constexpr double kObstacleCell = 1.0;  // m, cell of the obstacle lookup grid

// spawning and sampling
constexpr int kSampleAttempts = 40;      // random points tried for a free spot in a region
constexpr double kSpawnClearance = 0.1;  // m added to a body diameter: a sampled spot is free
constexpr int kSpawnRingSlots = 13;      // the spawn point and two rings of six around it
constexpr double kGoalSpread = 0.7;  // m, ring spacing of a group's members around a shared goal

// conversations: a ring of 0.8 m of circumference per member, at least 0.6 m in radius
constexpr double kConverseMinRadius = 0.6;     // m
constexpr double kConverseArcPerMember = 0.8;  // m

// seats: reached within 0.35 m; the chair and the table touching a seat (within 0.45 m of it)
// do not push its sitter, who owns a free zone of 0.6 m around the seat; standing up, the sitter
// steps 0.65 m out in front of the seat (a chair's depth and half a body), or gives up after 5 s
constexpr double kSeatReach = 0.35;           // m
constexpr double kSeatFurnitureReach = 0.45;  // m
constexpr double kSeatZoneRadius = 0.6;       // m
constexpr double kSeatStepOff = 0.65;         // m
constexpr double kStepOffTimeout = 5.0;       // s

// goals: a walking group counts a waypoint as passed 0.3 m further out; a stop that a crowd keeps
// an agent from reaching counts as reached within twice the goal tolerance after 30 s
constexpr double kGroupWaypointSlack = 0.3;  // m
constexpr double kStopTimeout = 30.0;        // s

// holding a spot: walk back at up to 0.6 m/s (1 m/s per metre off) when more than 0.1 m away
constexpr double kHoldDeadband = 0.1;  // m
constexpr double kHoldMaxSpeed = 0.6;  // m/s
constexpr double kHoldGain = 1.0;      // 1/s

// bending faces the nearest furniture within 1.5 m
constexpr double kFacingRange = 1.5;  // m

// the speed at which gait_cycle_nominal applies (Helbing & Molnar's mean desired speed)
constexpr double kNominalWalkSpeed = 1.34;  // m/s

// the presenter stands half turned toward the poster while gesturing
constexpr double kPresenterTurn = 0.9;  // rad
}  // namespace crowd_constants

/// The angle wrapped into [-pi, pi].
double WrapAngle(double a);

/// Ring offsets (m) for placing several people around one point: 0 for k = 0, then rings of six.
FloorPoint RingOffset(int k, double spacing);

/// "people[group].name", the field named in errors about a people group.
std::string PeopleField(size_t group, const char* name);

/// Sub-stage of a kSit or kBend task.
enum class ActionStage {
  kApproach,  // kSit: walking to the seat; kBend: not begun
  kAct,       // sitting down and seated / bent over, for the task's duration
  kRise,      // standing up (stand_up_time)
  kStepOff,   // kSit: stepping off the chair
};

/// One step of an agent's script, executed in order.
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

  /// A kGoTo task to `to`, stopping there when `stop_there` is set.
  static Task GoTo(const FloorPoint& to, bool stop_there) {
    Task t;
    t.kind = Kind::kGoTo;
    t.point = to;
    t.stop = stop_there;
    return t;
  }
};

/// A people group of the crowd script.
struct SocialForceModel::Group {
  std::vector<int> members;  // agent indices
  bool together = false;
  std::optional<FloorPoint> shared_goal;  // sampled once for the group
  std::optional<FloorPoint> converse_centre;
  double converse_radius = crowd_constants::kConverseMinRadius;
  double converse_phase = 0;  // rad, ring rotation
  std::mt19937_64 rng;
};

/// One person: its script, route, seat and the dynamics of the current substep.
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
  double task_time = 0;                        // s in the current task
  ActionStage stage = ActionStage::kApproach;  // of kSit / kBend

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
  bool immovable = false;  // sitting / bending: others cannot push it

  // dynamics of the current substep
  double ax = 0, ay = 0;
  double walk_distance = 0;
};

}  // namespace ldt::sim
