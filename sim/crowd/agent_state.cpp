#include "sim/crowd/agent_state.h"

namespace ldt::sim {

const char* PoseStateName(PoseState state) {
  switch (state) {
    case PoseState::kWalk:
      return "walk";
    case PoseState::kStand:
      return "stand";
    case PoseState::kSit:
      return "sit";
    case PoseState::kBend:
      return "bend";
    case PoseState::kGesture:
      return "gesture";
  }
  return "stand";
}

}  // namespace ldt::sim
