#pragma once
// Crowd motion: advances every agent by one fixed step of simulated time. Pure C++ (no MuJoCo):
// the world builder reads AgentStates and the humanoid animator turns them into joint angles.
#include <cstdint>
#include <memory>
#include <vector>

#include "scenes/scene.h"
#include "sim/crowd/agent_state.h"
#include "sim/crowd/crowd_spec.h"

namespace ldt::sim {

/// The robot as the crowd sees it (an obstacle, and the leader of kFollowRobot agents).
struct RobotFloorState {
  double x = 0, y = 0, yaw = 0;  // m, rad
  double vx = 0, vy = 0;         // m/s
  double radius = 0.3;           // m
};

/// Interface of crowd models; one instance per run (it owns the run's random generator).
class CrowdModel {
 public:
  virtual ~CrowdModel() = default;
  /// Advances all agents by `dt` seconds of simulated time.
  virtual void Step(double dt, const RobotFloorState& robot) = 0;
  /// Current states, one per agent ever scheduled, ordered by id (ids 1..N).
  virtual const std::vector<AgentState>& Agents() const = 0;
};

/// Builds the default crowd model (social forces) for a scene and crowd script, seeded.
/// Throws ldt::InputError when the script names a missing region or places no agents.
std::unique_ptr<CrowdModel> MakeCrowdModel(const CrowdSpec& spec,
                                           const scenes::SceneDescription& scene, uint64_t seed);

}  // namespace ldt::sim
