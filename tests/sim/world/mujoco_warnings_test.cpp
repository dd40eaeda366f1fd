// MuJoCo warnings become errors that name what the simulator was doing, per thread; and the test
// guard fails a test on a warning it did not allow.
#include "sim/world/mujoco_warnings.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <thread>

#include "common/error.h"
#include "sim/world/mujoco_handles.h"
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

// issue 13, unclear messages: MuJoCo cites a line of the generated MJCF, which the user never sees
TEST(MujocoErrors, ACompileErrorQuotesTheGeneratedLine) {
  const std::string mjcf =
      "<mujoco>\n<worldbody>\n<body name=\"base_link\">\n"
      "<geom name=\"base_link_visual_0\" type=\"box\" size=\"0.1 0.1\"/>\n</body>\n"
      "</worldbody>\n</mujoco>\n";
  try {
    LoadModelFromString(mjcf, "world of scene 'test'");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("world of scene 'test': MuJoCo rejected the world: ", 0), 0u)
        << message;
    EXPECT_NE(message.find("(line 4 of the generated MJCF: <geom name=\"base_link_visual_0\" "
                           "type=\"box\" size=\"0.1 0.1\"/>)"),
              std::string::npos)
        << message;
  }
}

TEST(MujocoWarningGuard, AnUnexpectedWarningFailsTheTest) {
  HookMujocoWarnings();  // the product's hook passes every warning on to the guard
  EXPECT_NONFATAL_FAILURE(mju_warning("unexpected"), "MuJoCo warning: unexpected");
  EXPECT_EQ(ErrorOf("frame 9"), "frame 9: MuJoCo warned: unexpected");
}

}  // namespace
}  // namespace ldt::sim
