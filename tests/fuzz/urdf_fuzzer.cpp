// libFuzzer target: the URDF robot loader (links, joints, cameras; TinyXML then urdfdom).
#include "robot/robot_model.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return ldt::fuzz::ReadOrRefuse(
      data, size, [](const std::string& text) { ldt::robot::LoadRobotModel(text, "fuzz.urdf"); });
}
