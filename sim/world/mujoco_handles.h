#pragma once
// RAII owners for MuJoCo's model (static) and data (dynamic state).
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace ldt::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles an MJCF document held in memory. `source_name` appears in error messages.
/// Throws ldt::InputError with MuJoCo's message (and the offending line) on failure.
ModelPtr LoadModelFromString(const std::string& mjcf, const std::string& source_name);

/// Allocates an mjData for `model`.
DataPtr MakeData(const mjModel* model);

}  // namespace ldt::sim
