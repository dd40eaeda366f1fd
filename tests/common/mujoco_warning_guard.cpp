#include "tests/common/mujoco_warning_guard.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <atomic>

namespace ldt::testing {
namespace {

std::atomic<int> allowed{0};

void FailOnWarning(const char* message) {
  if (allowed.load() > 0) return;
  ADD_FAILURE() << "MuJoCo warning: " << (message ? message : "");
}

// installed before the first test; the product's own hook (sim/world/mujoco_warnings.h) chains
// to it when it is installed later
class MujocoWarningGuard : public ::testing::Environment {
 public:
  void SetUp() override { mju_user_warning = &FailOnWarning; }
};

const ::testing::Environment* const kGuard =
    ::testing::AddGlobalTestEnvironment(new MujocoWarningGuard);

}  // namespace

ScopedAllowMujocoWarnings::ScopedAllowMujocoWarnings() {
  ++allowed;
}
ScopedAllowMujocoWarnings::~ScopedAllowMujocoWarnings() {
  --allowed;
}

}  // namespace ldt::testing
