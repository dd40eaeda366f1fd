#pragma once
// The MuJoCo warning guard of the tests (as MuJoCo's own test fixture has): linked into every
// test program that calls MuJoCo (ldtrack_add_test(... MUJOCO)), it hooks mju_user_warning before
// the first test, and a warning fails the running test with MuJoCo's message. A test that
// provokes a warning on purpose holds a ScopedAllowMujocoWarnings.
namespace ldt::testing {

/// While alive, MuJoCo warnings on any thread do not fail the running test.
class ScopedAllowMujocoWarnings {
 public:
  ScopedAllowMujocoWarnings();
  ~ScopedAllowMujocoWarnings();
  ScopedAllowMujocoWarnings(const ScopedAllowMujocoWarnings&) = delete;
  ScopedAllowMujocoWarnings& operator=(const ScopedAllowMujocoWarnings&) = delete;
};

}  // namespace ldt::testing
