#pragma once
// MuJoCo's warnings as errors. MuJoCo reports a problem it works around (a full visual geom
// buffer, a bad value, a compiler note) through mju_user_warning and carries on: the frame would
// be silently wrong, and by default the text goes to stdout and MUJOCO_LOG.TXT in the working
// directory. The project hooks the callback once, keeps each warning per thread, and every place
// that calls MuJoCo turns a kept warning into an error naming what it was doing.
#include <string>

namespace ldt::sim {

/// Installs the warning hook once per process (thread-safe). A handler installed before it (a
/// test's guard) still gets every warning after the hook has kept it.
void HookMujocoWarnings();

/// Throws ldt::InputError "<during>: MuJoCo warned: <message>" when MuJoCo warned on this thread
/// since the last call, and forgets the warnings; does nothing otherwise.
void ThrowIfMujocoWarned(const std::string& during);

/// Forgets this thread's kept warnings (after an error that already reports the failure).
void ForgetMujocoWarnings();

}  // namespace ldt::sim
