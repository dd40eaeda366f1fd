#pragma once
// The default robot's URDF text, embedded into the library at build time, so that it is found
// from any working directory.
#include <string>

namespace ldt::robot {

/// The text of robot/urdf/service_robot.urdf as it was when the library was built.
const std::string& DefaultRobotUrdf();

/// The name the embedded URDF goes by in messages ("service_robot.urdf").
const std::string& DefaultRobotUrdfName();

}  // namespace ldt::robot
