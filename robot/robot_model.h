#pragma once
// The robot as the simulator needs it: links with their visual geometry, joints, and cameras, all
// loaded from a URDF with urdfdom (urdf::parseURDF for the tree, urdf::parseSensor for the
// <sensor> camera elements). Immutable once loaded. Frames are REP-103 (x forward, y left, z up);
// the base frame B is the root link's frame. See robot/camera_spec.h for the camera conventions.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robot/camera_spec.h"

namespace ldt::robot {

/// A primitive shape of a URDF <visual> or <collision>, in its own frame (URDF conventions:
/// box centred, cylinder centred with its axis along z, sphere centred).
struct Geometry {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full box extents x, y, z (m)
  double radius = 0.0;                                 ///< cylinder / sphere radius (m)
  double length = 0.0;                                 ///< cylinder length along z (m)
  std::string mesh_filename;                           ///< mesh file name as written in the URDF
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

/// One <visual> (or <collision>, whose colour fields stay unset) of a link.
struct VisualSpec {
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< geometry pose in the link frame
  Geometry geometry;
  std::string material;                                        ///< material name ("" when none)
  Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);  ///< colour (grey when none given)
};

/// A link with its pose in the base frame (every joint at zero).
struct LinkSpec {
  std::string name;
  std::string parent_joint;  ///< "" for the root link
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  std::vector<VisualSpec> visuals;
  std::vector<VisualSpec> collisions;
};

/// A joint; the model is evaluated with every joint position at zero.
struct JointSpec {
  std::string name;
  std::string type;  ///< "fixed", "revolute", "continuous", "prismatic", "floating", "planar"
  std::string parent_link;
  std::string child_link;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
};

/// The loaded robot.
struct RobotModel {
  std::string name;                 ///< <robot name=...>
  std::string source_name;          ///< file name (or "<default>") the URDF came from
  std::string root_link;            ///< the base frame B
  std::vector<LinkSpec> links;      ///< parents before children (depth-first from the root)
  std::vector<JointSpec> joints;    ///< in the same order as their child links
  std::vector<CameraSpec> cameras;  ///< in the order of the <sensor> elements

  /// The link called name; throws ldt::InputError naming the robot when there is none.
  const LinkSpec& Link(const std::string& name) const&;
  /// The camera called name; throws ldt::InputError listing the robot's cameras when there is none.
  const CameraSpec& Camera(const std::string& name) const&;
  // a reference into a temporary model dangles (the sanitizer build found two tests doing it)
  const LinkSpec& Link(const std::string& name) && = delete;
  const CameraSpec& Camera(const std::string& name) && = delete;
  /// The camera names in model order.
  std::vector<std::string> CameraNames() const;
};

/// Options of the loader.
struct RobotLoadConfig {
  /// Camera rate (Hz) for a <sensor> without an update_rate attribute (urdfdom 3.0.1 does not
  /// read update_rate; this loader does).
  double default_camera_rate_hz = 30.0;
};

/// The deepest element nesting LoadRobotModel accepts (TinyXML parses recursively).
inline constexpr int kMaxUrdfNesting = 100;
/// The largest camera image width or height LoadRobotModel accepts, px.
inline constexpr int kMaxCameraPixels = 8192;

/// The element nesting depth of an XML text (comments, CDATA and declarations skipped), counted
/// up to `limit` + 1 at most; *line gets the line where counting stopped (1-based).
int ElementNestingDepth(const std::string& xml, int limit, int* line);

/// Parses urdf_xml (a whole URDF document) into a RobotModel. source_name names the input in
/// error messages. Throws ldt::InputError naming the element for malformed XML, duplicate or
/// unknown links, joints with an unknown parent/child, sensors on a missing link, non-camera
/// sensors, zero/negative image sizes, hfov outside (0, pi), near <= 0 or near >= far, a link with
/// two parent joints, image sizes above kMaxCameraPixels and nesting deeper than kMaxUrdfNesting.
RobotModel LoadRobotModel(const std::string& urdf_xml, const std::string& source_name,
                          const RobotLoadConfig& config = {});

/// Reads the URDF file at path and loads it (errors name the path).
RobotModel LoadRobotModelFile(const std::string& path, const RobotLoadConfig& config = {});

/// The default four-camera service robot (robot/urdf/service_robot.urdf, embedded at build time).
RobotModel LoadDefaultRobotModel();

}  // namespace ldt::robot
