// MuJoCo warnings become errors that name what the simulator was doing, per thread; and the test
// guard fails a test on a warning it did not allow.
#include "sim/world/mujoco_warnings.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <thread>

#include "common/error.h"
#include "tests/common/mujoco_warning_guard.h"

namespace ldt::sim {
namespace {

std::string ErrorOf(const std::string& during) {
  try {
    ThrowIfMujocoWarned(during);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MujocoWarnings, AWarningBecomesAnErrorNamingWhatWasDone) {
  HookMujocoWarnings();
  EXPECT_EQ(ErrorOf("frame 3"), "(no error)");
  {
    ldt::testing::ScopedAllowMujocoWarnings allow;
    mju_warning("Pre-allocated visual geom buffer is full. Increase maxgeom above 4000.");
  }
  EXPECT_EQ(ErrorOf("camera 0: building the visual scene"),
            "camera 0: building the visual scene: MuJoCo warned: Pre-allocated visual geom buffer "
            "is full. Increase maxgeom above 4000.");
  EXPECT_EQ(ErrorOf("frame 4"), "(no error)");  // reported once
}

TEST(MujocoWarnings, SeveralWarningsNameTheFirstAndCountTheRest) {
  HookMujocoWarnings();
  {
    ldt::testing::ScopedAllowMujocoWarnings allow;
    mju_warning("first");
    mju_warning("second");
    mju_warning("third");
  }
  EXPECT_EQ(ErrorOf("frame 1"), "frame 1: MuJoCo warned: first (and 2 more)");
}

TEST(MujocoWarnings, AnotherThreadsWarningIsNotThisThreads) {
  HookMujocoWarnings();
  std::string other;
  {
    ldt::testing::ScopedAllowMujocoWarnings allow;
    std::thread([&] {
      mju_warning("theirs");
      other = ErrorOf("their frame");
    }).join();
  }
  EXPECT_EQ(other, "their frame: MuJoCo warned: theirs");
  EXPECT_EQ(ErrorOf("my frame"), "(no error)");
}

TEST(MujocoWarningGuard, AnUnexpectedWarningFailsTheTest) {
  HookMujocoWarnings();  // the product's hook passes every warning on to the guard
  EXPECT_NONFATAL_FAILURE(mju_warning("unexpected"), "MuJoCo warning: unexpected");
  EXPECT_EQ(ErrorOf("frame 9"), "frame 9: MuJoCo warned: unexpected");
}

}  // namespace
}  // namespace ldt::sim
