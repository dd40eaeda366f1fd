#pragma once
// What the crowd model tells the rest of the simulation about one person at one instant.
// World frame: REP-103 (x, y on the floor, z up), metres, radians, seconds of simulated time.

namespace ldt::sim {

/// Body posture the humanoid animator renders and ground truth records.
enum class PoseState { kWalk, kStand, kSit, kBend, kGesture };

/// Lower-case name of a pose state ("walk", "stand", "sit", "bend", "gesture").
const char* PoseStateName(PoseState state);

/// Kinematic state of one agent. `present` is false before it enters and after it leaves the
/// scene: absent agents are not rendered and have no ground truth.
struct AgentState {
  int id = 0;  // global person id (>= 1), identical in every camera
  bool present = true;
  double x = 0, y = 0;    // m, pelvis projected on the floor
  double yaw = 0;         // rad, facing direction
  double vx = 0, vy = 0;  // m/s
  PoseState pose = PoseState::kStand;
  double pose_time = 0;  // s since the current pose state began (drives transitions)
  PoseState previous_pose = PoseState::kStand;  // the pose state before `pose` (blended out of)
  double gait_phase = 0;           // rad, walk cycle phase (advances with distance walked)
  double seat_height = 0.45;       // m, used when sitting
  double gait_cycle_length = 1.4;  // m walked per full gait cycle (two steps) at the current speed
  int group_index = 0;             // index of the scenario `people:` entry this agent comes from
};

}  // namespace ldt::sim
