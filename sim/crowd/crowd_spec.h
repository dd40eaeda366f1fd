#pragma once
// The scripted crowd of a scenario: who enters where and when, where they go, what they do.
// Plain data, validated by the scenario loader; the crowd model turns it into AgentStates.
#include <optional>
#include <string>
#include <vector>

namespace ldt::sim {

/// A 2-D point on the floor, metres.
struct FloorPoint {
  double x = 0, y = 0;
};

/// What an agent does once it reaches (or instead of) its goals.
enum class Behaviour {
  kWalk,         // walk the waypoint list, then leave (or stop, see `leave_at_end`)
  kStand,        // stand idle with sway at the spawn point
  kConverse,     // stand facing the group centre
  kSit,          // walk to a seat, sit down (optionally stand up after `sit_duration`)
  kBend,         // walk to a spot, bend over (a table, a poster), straighten after a while
  kPresent,      // stand and gesture (a presenter pointing)
  kFollowRobot,  // follow the robot at a distance (the robot guides)
};

/// One line of the scenario's `people:` list: `count` agents sharing a script.
struct PeopleGroupSpec {
  int count = 1;
  std::optional<std::string> spawn_region;  // a scene region name, or
  std::optional<FloorPoint> spawn_point;    // an explicit point
  std::vector<FloorPoint> waypoints;        // visited in order
  std::optional<std::string> goal_region;   // a random goal inside this region (after waypoints)
  Behaviour behaviour = Behaviour::kWalk;
  double start_time = 0.0;              // s, when the first agent of the group enters
  double spawn_interval = 0.0;          // s between successive agents of the group
  std::optional<double> speed;          // m/s; default: drawn from N(1.34, 0.26)
  bool walk_together = false;           // a social group: shared goals, cohesion force
  bool leave_at_end = true;             // walk agents disappear after their last waypoint
  bool loop = false;                    // repeat the waypoint list forever
  double action_duration = 8.0;         // s of sitting / bending / presenting before moving on
  std::optional<std::string> clothing;  // "similar": near-identical clothes within the group
};

/// The whole crowd of a scenario.
struct CrowdSpec {
  std::vector<PeopleGroupSpec> groups;
};

}  // namespace ldt::sim
