#include "sim/world/mujoco_handles.h"

#include <cstring>
#include <regex>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "common/text.h"
#include "sim/world/mujoco_warnings.h"

namespace ldt::sim {
namespace {

// MuJoCo's compile errors cite "line = N" of the document it was given, which the user never
// sees (it is generated from the scenario and the URDF): the line itself, whose element names
// carry the URDF link or the scene part they came from; "" when the error cites no line
std::string QuoteMjcfLine(const std::string& mjcf, const std::string& error) {
  std::smatch m;
  if (!std::regex_search(error, m, std::regex("line = ([0-9]+)"))) return "";
  const long line = std::stol(m[1].str());
  std::istringstream in(mjcf);
  std::string text;
  for (long k = 0; k < line && std::getline(in, text); ++k) {
  }
  text = Trim(text);
  if (text.size() > 200) text = text.substr(0, 200) + "...";
  return text.empty() ? "" : " (line " + m[1].str() + " of the generated MJCF: " + text + ")";
}

}  // namespace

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
  if (!model) {
    ForgetMujocoWarnings();  // the compile error is the report
    throw InputError(source_name + ": MuJoCo rejected the world: " + std::string(error) +
                     QuoteMjcfLine(mjcf, error));
  }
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
