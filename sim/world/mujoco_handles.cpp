#include "sim/world/mujoco_handles.h"

#include <cstring>
#include <vector>

#include "common/error.h"
#include "sim/world/mujoco_warnings.h"

namespace ldt::sim {

ModelPtr LoadModelFromString(const std::string& mjcf, const std::string& source_name) {
  HookMujocoWarnings();
  // compile through a one-file virtual file system: nothing touches the disk
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* kName = "world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(mjcf.size())) != 0) {
    throw InputError(source_name + ": cannot allocate MuJoCo VFS for the world document");
  }
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], mjcf.data(), mjcf.size());
  char error[1024] = {0};
  mjModel* model = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model) throw InputError(source_name + ": MuJoCo rejected the world: " + error);
  ModelPtr owned(model);
  ThrowIfMujocoWarned(source_name + ": compiling the world");
  return owned;
}

DataPtr MakeData(const mjModel* model) {
  mjData* data = mj_makeData(model);
  LDT_CHECK(data != nullptr, "mj_makeData failed");
  DataPtr owned(data);
  ThrowIfMujocoWarned("allocating the simulation state");
  return owned;
}

}  // namespace ldt::sim
