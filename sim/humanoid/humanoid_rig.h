#pragma once
// The humanoid animator: turns an AgentState (floor position, yaw, pose state, gait phase) into
// the person's qpos (free root + joint angles). Kinematic only: nothing is simulated dynamically.
#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "sim/crowd/agent_state.h"
#include "sim/humanoid/humanoid_body.h"

namespace ldt::sim {

/// Joint angles of one posture, radians, in kHumanoidJoints order, and the pelvis height, m.
struct JointPose {
  std::array<double, 14> angles{};
  double pelvis_height = 0;
  double pelvis_forward = 0;  // m, shift of the pelvis along the facing direction (sitting)
};

/// Walk-cycle design facts, for tests and documentation. The stance foot stays planted: in the
/// body frame it moves backward at exactly the body's speed, because the gait phase advances
/// 2 pi per `gait_cycle_length` metres walked (stride = step length = gait_cycle_length / 2).
/// Each leg is in stance for half the cycle (left: phase in [0, pi), right: [pi, 2 pi)); legs are
/// posed by two-link inverse kinematics, the foot kept flat. Stated tolerance: the stance foot's
/// world position drifts less than kStanceFootTolerance over one stance phase when the speed is
/// constant (the residue is the IK reach limit at very long strides).
constexpr double kStanceFootTolerance = 0.03;  // m

/// Transition time between pose states, s: 1.0 into and out of sitting (the crowd model's seat
/// slide and stand-up times), 0.6 otherwise.
double PoseTransitionTime(PoseState from, PoseState to);

/// The posture of a person with dimensions `d` in `state` (walk cycle, stand sway, sit, bend,
/// gesture), blended smoothly from `state.previous_pose` over PoseTransitionTime by
/// `state.pose_time`. A pure function of its arguments.
JointPose PoseFor(const AgentState& state, const BodyDimensions& d, double time_s);

class HumanoidRig {
 public:
  /// Binds to the joints of the person whose bodies and joints are named "<prefix>...".
  /// Throws ldt::InternalError if the model lacks them.
  HumanoidRig(const mjModel* model, const std::string& prefix, const Appearance& appearance);

  /// Writes the person's qpos for `state` at simulated time `time_s`; an absent person is parked
  /// far outside every camera's view.
  void Apply(const AgentState& state, double time_s, mjData* data) const;

  const BodyDimensions& dimensions() const { return dims_; }

 private:
  BodyDimensions dims_;
  int root_qpos_ = -1;
  std::array<int, 14> joint_qpos_{};
};

}  // namespace ldt::sim
