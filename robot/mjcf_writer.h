#pragma once
// The robot as MJCF text for inclusion inside a <worldbody>: a mocap root body (the base pose is
// kinematic: the simulator writes mocap_pos / mocap_quat of "<prefix>base" every frame, so the
// root must be a direct child of <worldbody>), one nested child body per link, geoms from the
// URDF visuals and a MuJoCo <camera> at each camera. The robot library emits text only; it does
// not depend on MuJoCo.
#include <string>

#include "robot/robot_model.h"

namespace ldt::robot {

/// The geom group of every robot geom, so renderers and ground truth can tell robot from world.
constexpr int kRobotGeomGroup = 3;

/// MJCF <body> tree of the robot (a string to place inside <worldbody>). Bodies and geoms are
/// named "<prefix>base" (the root link) and "<prefix><link>" / "<prefix><link>_visual<i>";
/// cameras keep their sensor names ("front", ...), so they must be unique in the whole model.
/// Geoms: box/cylinder/sphere visuals with the URDF material colour as rgba, group
/// kRobotGeomGroup, contype = conaffinity = 0 (no contacts); mesh visuals and collision
/// elements are not emitted (an XML comment marks each skipped mesh). Joints are not emitted:
/// every joint stays at zero. Each camera is placed at its frame C with MuJoCo's axes (looks
/// along the link's +x, image up along +z) and fovy = CameraSpec::fovy_deg.
std::string RobotBodyMjcf(const RobotModel& robot, const std::string& prefix);

/// The MuJoCo body name of the robot's root ("<prefix>base"), whose mocap pose moves the robot.
std::string RobotRootBodyName(const std::string& prefix);

}  // namespace ldt::robot
