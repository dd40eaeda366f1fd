#include "robot/mjcf_writer.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "common/error.h"
#include "common/text.h"

namespace ldt::robot {
namespace {

// shortest decimal text that reads back as the same double (-0 as 0)
std::string Num(double value) {
  if (value == 0.0) return "0";
  for (int precision : {12, 15, 17}) {
    std::ostringstream os;
    os.precision(precision);
    os << value;
    if (precision == 17 || std::strtod(os.str().c_str(), nullptr) == value) return os.str();
  }
  return "0";
}

// a colour channel: urdfdom stores floats, so the shortest text that reads back as that float
std::string Channel(double value) {
  const float f = static_cast<float>(value);
  for (int precision = 6; precision < 9; ++precision) {
    std::ostringstream os;
    os.precision(precision);
    os << f;
    if (std::strtof(os.str().c_str(), nullptr) == f) return os.str();
  }
  std::ostringstream os;
  os.precision(9);
  os << f;
  return os.str();
}

// a pose coordinate, with rounding noise of trigonometry (|v| < 1e-15) written as 0
std::string Coord(double value) {
  return Num(std::abs(value) < 1e-15 ? 0.0 : value);
}

std::string Vec(const Eigen::Vector3d& v) {
  return Coord(v.x()) + " " + Coord(v.y()) + " " + Coord(v.z());
}

// pos="..." quat="w x y z" of a pose (attributes omitted when identity)
std::string PoseAttributes(const Eigen::Isometry3d& X) {
  std::string out;
  if (!X.translation().isZero(0.0)) out += " pos=\"" + Vec(X.translation()) + "\"";
  Eigen::Quaterniond q(X.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  if (!(q.vec().isZero(0.0))) {
    out += " quat=\"" + Coord(q.w()) + " " + Coord(q.x()) + " " + Coord(q.y()) + " " +
           Coord(q.z()) + "\"";
  }
  return out;
}

// text safe inside an XML comment (no "--")
std::string CommentText(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == '-' && !out.empty() && out.back() == '-') ? '_' : c;
  return out;
}

void WriteGeoms(const LinkSpec& link, const std::string& prefix, const std::string& indent,
                std::ostringstream* os) {
  for (size_t i = 0; i < link.visuals.size(); ++i) {
    const VisualSpec& visual = link.visuals[i];
    const Geometry& g = visual.geometry;
    std::string type_and_size;
    switch (g.type) {
      case Geometry::Type::kBox:
        type_and_size = "type=\"box\" size=\"" + Vec(g.box_size / 2.0) + "\"";
        break;
      case Geometry::Type::kCylinder:
        type_and_size =
            "type=\"cylinder\" size=\"" + Num(g.radius) + " " + Num(g.length / 2.0) + "\"";
        break;
      case Geometry::Type::kSphere:
        type_and_size = "type=\"sphere\" size=\"" + Num(g.radius) + "\"";
        break;
      case Geometry::Type::kMesh:
        *os << indent << "<!-- link " << CommentText(link.name) << " visual " << i << ": mesh "
            << CommentText(g.mesh_filename) << " skipped (robot meshes are not rendered) -->\n";
        continue;
    }
    const Eigen::Vector4d& c = visual.rgba;
    *os << indent << "<geom name=\"" << XmlEscape(prefix + link.name) << "_visual" << i << "\" "
        << type_and_size << PoseAttributes(visual.X_LG) << " rgba=\"" << Channel(c[0]) << " "
        << Channel(c[1]) << " " << Channel(c[2]) << " " << Channel(c[3]) << "\" group=\""
        << kRobotGeomGroup << "\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
}

void WriteCameras(const RobotModel& robot, const LinkSpec& link, const std::string& indent,
                  std::ostringstream* os) {
  for (const CameraSpec& camera : robot.cameras) {
    if (camera.link != link.name) continue;
    // MuJoCo's camera frame M in the link: X_LM = X_LC R_CM
    Eigen::Isometry3d X_LM = camera.X_LC;
    X_LM.linear() = camera.X_LC.linear() * RotationCameraToMujoco();
    *os << indent << "<camera name=\"" << XmlEscape(camera.name) << "\" mode=\"fixed\""
        << PoseAttributes(X_LM) << " fovy=\"" << Num(camera.fovy_deg) << "\"/>\n";
  }
}

// writes the body of link (parent: its parent link, null for the root) and its subtree
void WriteBody(const RobotModel& robot, const LinkSpec& link, const LinkSpec* parent,
               const std::map<std::string, std::vector<const LinkSpec*>>& children,
               const std::string& prefix, int depth, std::ostringstream* os) {
  const std::string indent(2 * depth, ' ');
  if (parent == nullptr) {
    *os << indent << "<body name=\"" << XmlEscape(RobotRootBodyName(prefix))
        << "\" mocap=\"true\">\n";
  } else {
    // the link frame in its parent link frame (every joint at zero)
    *os << indent << "<body name=\"" << XmlEscape(prefix + link.name) << "\""
        << PoseAttributes(parent->X_BL.inverse() * link.X_BL) << ">\n";
  }
  WriteGeoms(link, prefix, indent + "  ", os);
  WriteCameras(robot, link, indent + "  ", os);
  const auto it = children.find(link.name);
  if (it != children.end()) {
    for (const LinkSpec* child : it->second) {
      WriteBody(robot, *child, &link, children, prefix, depth + 1, os);
    }
  }
  *os << indent << "</body>\n";
}

}  // namespace

std::string RobotRootBodyName(const std::string& prefix) {
  return prefix + "base";
}

std::string RobotBodyMjcf(const RobotModel& robot, const std::string& prefix) {
  LDT_CHECK(!robot.links.empty(), "robot " << robot.name << " has no links");
  // children of each link, in model order
  std::map<std::string, std::vector<const LinkSpec*>> children;
  for (const JointSpec& joint : robot.joints) {
    children[joint.parent_link].push_back(&robot.Link(joint.child_link));
  }

  std::ostringstream os;
  os << "<!-- robot " << CommentText(robot.name) << " from " << CommentText(robot.source_name)
     << ": mocap root, kinematic; joints fixed at zero -->\n";
  WriteBody(robot, robot.Link(robot.root_link), nullptr, children, prefix, 0, &os);
  return os.str();
}

}  // namespace ldt::robot
