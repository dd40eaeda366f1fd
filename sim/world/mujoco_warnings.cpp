#include "sim/world/mujoco_warnings.h"

#include <mujoco/mujoco.h>

#include <mutex>
#include <vector>

#include "common/error.h"

namespace ldt::sim {
namespace {

// warnings of this thread's MuJoCo calls since the last check (the callback runs on the caller)
thread_local std::vector<std::string> pending_warnings;
void (*previous_handler)(const char*) = nullptr;

void KeepWarning(const char* message) {
  pending_warnings.emplace_back(message ? message : "");
  if (previous_handler) previous_handler(message);
}

}  // namespace

void HookMujocoWarnings() {
  static std::once_flag once;
  std::call_once(once, [] {
    previous_handler = mju_user_warning;
    mju_user_warning = &KeepWarning;
  });
}

void ThrowIfMujocoWarned(const std::string& during) {
  if (pending_warnings.empty()) return;
  std::string text = during + ": MuJoCo warned: " + pending_warnings.front();
  if (pending_warnings.size() > 1)
    text += " (and " + std::to_string(pending_warnings.size() - 1) + " more)";
  pending_warnings.clear();
  throw InputError(text);
}

void ForgetMujocoWarnings() {
  pending_warnings.clear();
}

}  // namespace ldt::sim
