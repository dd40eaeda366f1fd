#include "robot/robot_model.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "robot/default_robot_urdf.h"

namespace ldt::robot {
namespace {

// collects the messages urdfdom logs through console_bridge while it parses, so that they end up
// in our error message instead of on stderr (console_bridge's handler is global: one parse at a
// time, which is how the loader is used)
class CapturedUrdfdomLog : public console_bridge::OutputHandler {
 public:
  CapturedUrdfdomLog() { console_bridge::useOutputHandler(this); }
  ~CapturedUrdfdomLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedUrdfdomLog(const CapturedUrdfdomLog&) = delete;
  CapturedUrdfdomLog& operator=(const CapturedUrdfdomLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_.push_back(text);
  }
  // the messages since the last call, joined with "; " (empty when none)
  std::string Take() {
    std::string joined;
    for (const std::string& m : messages_) joined += (joined.empty() ? "" : "; ") + m;
    messages_.clear();
    return joined;
  }

 private:
  std::vector<std::string> messages_;
};

// the validation messages of one URDF, each prefixed with "source:line: "
class Problems {
 public:
  explicit Problems(std::string source) : source_(std::move(source)) {}
  void Add(const TiXmlElement* element, const std::string& message) {
    std::string where = source_;
    if (element != nullptr && element->Row() > 0) where += ":" + std::to_string(element->Row());
    lines_.push_back(where + ": " + message);
  }
  void ThrowIfAny() const {
    if (lines_.empty()) return;
    std::string text;
    for (const std::string& line : lines_) text += (text.empty() ? "" : "\n") + line;
    throw InputError(text);
  }

 private:
  std::string source_;
  std::vector<std::string> lines_;
};

std::string Quoted(const std::string& s) {
  return "\"" + s + "\"";
}

std::string Attribute(const TiXmlElement* element, const char* name) {
  const char* value = element->Attribute(name);
  return value == nullptr ? std::string() : std::string(value);
}

std::string NumberText(double value) {
  std::ostringstream os;
  os << value;
  return os.str();
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return X;
}

std::string JointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

Geometry ToGeometry(const urdf::Geometry& g) {
  Geometry out;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      out.type = Geometry::Type::kBox;
      out.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
      out.type = Geometry::Type::kCylinder;
      out.radius = cylinder.radius;
      out.length = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      out.type = Geometry::Type::kSphere;
      out.radius = static_cast<const urdf::Sphere&>(g).radius;
      break;
    }
    default: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      out.type = Geometry::Type::kMesh;
      out.mesh_filename = mesh.filename;
      out.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      break;
    }
  }
  return out;
}

// the 1-based line of byte `pos` of `text`
int LineOfOffset(const std::string& text, size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

// a comment or DOCTYPE that is never closed swallows the rest of the file, and TinyXML then only
// reports that there is no root element: what is open, with its line in *line; "" when nothing is
std::string UnclosedMarkup(const std::string& xml, int* line) {
  for (size_t pos = xml.find("<!--"); pos != std::string::npos; pos = xml.find("<!--", pos)) {
    const size_t end = xml.find("-->", pos + 4);
    if (end == std::string::npos) {
      *line = LineOfOffset(xml, pos);
      return "comment <!-- is never closed with -->";
    }
    pos = end + 3;
  }
  const size_t doctype = xml.find("<!DOCTYPE");
  if (doctype != std::string::npos) {
    const size_t close = xml.find('>', doctype);
    const size_t next = xml.find('<', doctype + 1);
    if (close == std::string::npos || (next != std::string::npos && next < close)) {
      *line = LineOfOffset(xml, doctype);
      return "<!DOCTYPE is not closed with > before the next element";
    }
  }
  return "";
}

// the shapes of one link's <visual> and <collision> elements: every size a positive finite number
// (urdfdom drops a visual whose size does not parse, "nan" among them, without a word)
void CheckShapeSizes(const TiXmlElement* link, const std::string& link_name, Problems* problems) {
  const std::map<std::string, std::vector<std::pair<const char*, size_t>>> kSizes = {
      {"box", {{"size", 3}}},
      {"sphere", {{"radius", 1}}},
      {"cylinder", {{"radius", 1}, {"length", 1}}}};
  for (const char* part : {"visual", "collision"}) {
    for (const TiXmlElement* e = link->FirstChildElement(part); e != nullptr;
         e = e->NextSiblingElement(part)) {
      const TiXmlElement* geometry = e->FirstChildElement("geometry");
      const TiXmlElement* shape = geometry ? geometry->FirstChildElement() : nullptr;
      if (shape == nullptr) continue;
      const auto sizes = kSizes.find(shape->Value());
      if (sizes == kSizes.end()) continue;  // a mesh: its file and scale are urdfdom's
      for (const auto& [attribute, count] : sizes->second) {
        const std::string text = Attribute(shape, attribute);
        std::vector<std::string> fields;
        std::istringstream words(text);
        for (std::string w; words >> w;) fields.push_back(w);
        bool good = fields.size() == count;
        for (const std::string& f : fields) {
          const std::optional<double> v = ParseDouble(f);
          good = good && v && std::isfinite(*v) && *v > 0;
        }
        if (!good) {
          problems->Add(shape,
                        "link " + Quoted(link_name) + ": " + part + " " + shape->Value() + " " +
                            attribute + "=\"" + text + "\" must be " +
                            (count == 1 ? "a positive finite number"
                                        : std::to_string(count) + " positive finite numbers"));
        }
      }
    }
  }
}

// pre-checks on the raw XML, so that errors name the element (urdfdom only says "failed")
void CheckTreeElements(const TiXmlElement* robot, const std::string& robot_name,
                       std::set<std::string>* link_names, Problems* problems) {
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const std::string name = Attribute(link, "name");
    if (name.empty()) {
      problems->Add(link, "a <link> has no name attribute");
    } else if (!link_names->insert(name).second) {
      problems->Add(link, "link " + Quoted(name) + " is defined twice");
    }
    CheckShapeSizes(link, name, problems);
  }
  std::set<std::string> joint_names;
  std::map<std::string, std::string> parent_joint;  // child link -> the first joint naming it
  std::map<std::string, std::string> parent_link;   // child link -> that joint's parent link
  std::map<std::string, const TiXmlElement*> joint_element;
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const std::string name = Attribute(joint, "name");
    if (name.empty()) {
      problems->Add(joint, "a <joint> has no name attribute");
      continue;
    }
    if (!joint_names.insert(name).second) {
      problems->Add(joint, "joint " + Quoted(name) + " is defined twice");
    }
    for (const char* role : {"parent", "child"}) {
      const TiXmlElement* end = joint->FirstChildElement(role);
      const std::string link = end == nullptr ? std::string() : Attribute(end, "link");
      if (link.empty()) {
        problems->Add(joint, "joint " + Quoted(name) + ": missing <" + role + " link=\"...\"/>");
      } else if (link_names->count(link) == 0) {
        problems->Add(joint, "joint " + Quoted(name) + ": " + role + " link " + Quoted(link) +
                                 " is not a link of robot " + Quoted(robot_name));
      } else if (std::string(role) == "child") {
        const TiXmlElement* parent = joint->FirstChildElement("parent");
        if (parent != nullptr && Attribute(parent, "link") == link) {
          problems->Add(joint, "joint " + Quoted(name) + ": parent and child are the same link " +
                                   Quoted(link));
          continue;
        }
        const auto [first, fresh] = parent_joint.emplace(link, name);
        if (fresh && parent != nullptr) {
          parent_link[link] = Attribute(parent, "link");
          joint_element[name] = joint;
        }
        if (!fresh) {
          problems->Add(joint, "link " + Quoted(link) + " has two parent joints (" +
                                   Quoted(first->second) + " and " + Quoted(name) +
                                   "): the links of a URDF form a tree");
        }
      }
    }
  }
  // a loop of joints (a -> b -> a) leaves every link of it with one parent, and urdfdom's model of
  // it never frees (found by tests/fuzz/urdf_fuzzer): walk up from each link
  std::set<std::string> in_reported_loop;
  for (const auto& [start, unused] : parent_link) {
    if (in_reported_loop.count(start)) continue;
    std::vector<std::string> chain = {start};
    for (size_t steps = 0; steps <= parent_link.size(); ++steps) {
      const auto up = parent_link.find(chain.back());
      if (up == parent_link.end()) break;
      if (up->second == start) {
        const std::string& joint = parent_joint.at(start);
        problems->Add(joint_element.at(joint),
                      "joint " + Quoted(joint) + " closes a loop of joints through link " +
                          Quoted(start) + ": the links of a URDF form a tree");
        in_reported_loop.insert(chain.begin(), chain.end());
        break;
      }
      chain.push_back(up->second);
    }
  }
}

// one <sensor> element -> a CameraSpec (pose still relative to its link); false on a problem
bool ParseCameraSensor(const TiXmlElement* element, const std::string& robot_name,
                       const std::set<std::string>& link_names, const RobotLoadConfig& config,
                       CapturedUrdfdomLog* log, Problems* problems, CameraSpec* camera) {
  const std::string name = Attribute(element, "name");
  const std::string what = "sensor " + Quoted(name);
  if (name.empty()) {
    problems->Add(element, "a <sensor> has no name attribute");
    return false;
  }
  // urdfdom's parser (it takes a mutable element but does not change it)
  urdf::Sensor sensor;
  const bool parsed = urdf::parseSensor(sensor, const_cast<TiXmlElement*>(element));
  const std::string urdfdom_says = log->Take();
  const auto urdf_camera = std::dynamic_pointer_cast<urdf::Camera>(sensor.sensor);
  if (!parsed || urdf_camera == nullptr) {
    problems->Add(element, what +
                               ": not a valid camera sensor (expected <camera><image width= "
                               "height= format= hfov= near= far=/></camera>)" +
                               (urdfdom_says.empty() ? "" : ": urdfdom: " + urdfdom_says));
    return false;
  }
  bool ok = true;
  if (sensor.parent_link_name.empty()) {
    problems->Add(element, what + ": missing parent_link_name");
    ok = false;
  } else if (link_names.count(sensor.parent_link_name) == 0) {
    problems->Add(element, what + ": parent_link_name " + Quoted(sensor.parent_link_name) +
                               " is not a link of robot " + Quoted(robot_name));
    ok = false;
  }
  // image size from the raw attributes: urdfdom stores them unsigned, so -5 would wrap around
  const TiXmlElement* image = element->FirstChildElement("camera")->FirstChildElement("image");
  for (const char* key : {"width", "height"}) {
    const std::string text = Attribute(image, key);
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || value <= 0) {
      problems->Add(
          image, what + ": image " + key + " must be a positive integer (px), got " + Quoted(text));
      ok = false;
    } else if (value > kMaxCameraPixels) {
      problems->Add(image, what + ": image " + key + " must be at most " +
                               std::to_string(kMaxCameraPixels) + " px, got " + text);
      ok = false;
    }
  }
  if (!(urdf_camera->hfov > 0.0 && urdf_camera->hfov < M_PI)) {
    problems->Add(image,
                  what + ": hfov must be in (0, pi) rad, got " + NumberText(urdf_camera->hfov));
    ok = false;
  }
  if (!(urdf_camera->near > 0.0)) {
    problems->Add(image, what + ": near must be > 0 m, got " + NumberText(urdf_camera->near));
    ok = false;
  } else if (!(urdf_camera->near < urdf_camera->far)) {
    problems->Add(image, what + ": near (" + NumberText(urdf_camera->near) +
                             " m) must be less than far (" + NumberText(urdf_camera->far) + " m)");
    ok = false;
  }
  double rate_hz = config.default_camera_rate_hz;
  if (element->Attribute("update_rate") != nullptr &&
      (element->QueryDoubleAttribute("update_rate", &rate_hz) != TIXML_SUCCESS ||
       !(rate_hz > 0.0) || !std::isfinite(rate_hz))) {
    problems->Add(element, what + ": update_rate must be a number > 0 (Hz), got " +
                               Quoted(Attribute(element, "update_rate")));
    ok = false;
  }
  if (!ok) return false;

  camera->name = name;
  camera->link = sensor.parent_link_name;
  camera->width = static_cast<int>(urdf_camera->width);
  camera->height = static_cast<int>(urdf_camera->height);
  camera->hfov = urdf_camera->hfov;
  camera->near = urdf_camera->near;
  camera->far = urdf_camera->far;
  camera->rate_hz = rate_hz;
  // the sensor <origin> is the optical frame O in the link (urdfdom's convention): X_LC = X_LO R_OC
  Eigen::Isometry3d X_OC = Eigen::Isometry3d::Identity();
  X_OC.linear() = RotationCameraToOptical().transpose();
  camera->X_LC = ToIsometry(sensor.origin) * X_OC;
  ComputeIntrinsics(camera);
  return true;
}

// depth-first walk from link: fills links and joints, parents first
void AddSubtree(const urdf::Link& link, const Eigen::Isometry3d& X_BL, RobotModel* model) {
  LinkSpec spec;
  spec.name = link.name;
  spec.X_BL = X_BL;
  if (const auto joint = link.parent_joint) spec.parent_joint = joint->name;
  for (const auto& visual : link.visual_array) {
    if (visual == nullptr || visual->geometry == nullptr) continue;
    VisualSpec v;
    v.X_LG = ToIsometry(visual->origin);
    v.geometry = ToGeometry(*visual->geometry);
    v.material = visual->material_name;
    if (visual->material != nullptr) {
      const urdf::Color& c = visual->material->color;
      v.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
    }
    spec.visuals.push_back(v);
  }
  for (const auto& collision : link.collision_array) {
    if (collision == nullptr || collision->geometry == nullptr) continue;
    VisualSpec c;
    c.X_LG = ToIsometry(collision->origin);
    c.geometry = ToGeometry(*collision->geometry);
    spec.collisions.push_back(c);
  }
  model->links.push_back(spec);

  for (const auto& joint : link.child_joints) {
    JointSpec j;
    j.name = joint->name;
    j.type = JointTypeName(joint->type);
    j.parent_link = joint->parent_link_name;
    j.child_link = joint->child_link_name;
    j.X_PJ = ToIsometry(joint->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    model->joints.push_back(j);
    // every joint at zero: the child frame is the joint frame
    for (const auto& child : link.child_links) {
      if (child->name == j.child_link) AddSubtree(*child, X_BL * j.X_PJ, model);
    }
  }
}

}  // namespace

const LinkSpec& RobotModel::Link(const std::string& link_name) const& {
  for (const LinkSpec& link : links) {
    if (link.name == link_name) return link;
  }
  throw InputError("robot " + Quoted(name) + " has no link " + Quoted(link_name));
}

const CameraSpec& RobotModel::Camera(const std::string& camera_name) const& {
  std::string known;
  for (const CameraSpec& camera : cameras) {
    if (camera.name == camera_name) return camera;
    known += (known.empty() ? "" : ", ") + camera.name;
  }
  throw InputError("robot " + Quoted(name) + " has no camera " + Quoted(camera_name) +
                   " (cameras: " + known + ")");
}

std::vector<std::string> RobotModel::CameraNames() const {
  std::vector<std::string> names;
  for (const CameraSpec& camera : cameras) names.push_back(camera.name);
  return names;
}

int ElementNestingDepth(const std::string& xml, int limit, int* line) {
  int depth = 0, deepest = 0;
  *line = 1;
  for (size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '\n') ++*line;
    if (xml[i] != '<' || i + 1 >= xml.size()) continue;
    const char next = xml[i + 1];
    if (next == '!' || next == '?') {  // comment, CDATA, DOCTYPE, declaration: skip to its end
      const char* end = xml.compare(i, 4, "<!--") == 0        ? "-->"
                        : xml.compare(i, 9, "<![CDATA[") == 0 ? "]]>"
                                                              : ">";
      const size_t close = xml.find(end, i + 2);
      const size_t stop = close == std::string::npos ? xml.size() : close;
      *line += static_cast<int>(std::count(xml.begin() + i, xml.begin() + stop, '\n'));
      i = stop;
      continue;
    }
    if (next == '/') {
      --depth;
      continue;
    }
    const size_t close = xml.find('>', i);
    if (close == std::string::npos) break;             // TinyXML reports the unterminated tag
    if (close > i && xml[close - 1] == '/') continue;  // <empty/>
    deepest = std::max(deepest, ++depth);
    if (deepest > limit) return deepest;
  }
  return deepest;
}

RobotModel LoadRobotModel(const std::string& urdf_xml, const std::string& source_name,
                          const RobotLoadConfig& config) {
  // bounded nesting first: TinyXML parses recursively and a deep file overflows the stack
  int line = 0;
  if (ElementNestingDepth(urdf_xml, kMaxUrdfNesting, &line) > kMaxUrdfNesting) {
    throw InputError(source_name + ":" + std::to_string(line) + ": elements nested deeper than " +
                     std::to_string(kMaxUrdfNesting) + " levels (a URDF needs about 5)");
  }
  // UTF-8 first: TinyXML 2.6.2 steps over the end of the text after a truncated multi-byte
  // sequence (a heap-buffer-overflow found by tests/fuzz/urdf_fuzzer)
  if (const size_t bad = FirstInvalidUtf8(urdf_xml); bad != std::string::npos) {
    const int bad_line = LineOfOffset(urdf_xml, bad);
    char byte[8];
    std::snprintf(byte, sizeof(byte), "0x%02X", static_cast<unsigned char>(urdf_xml[bad]));
    throw InputError(source_name + ":" + std::to_string(bad_line) + ": not UTF-8 text (byte " +
                     byte + " at offset " + std::to_string(bad) + ")");
  }
  // well-formed XML with a <robot> root
  TiXmlDocument document;
  document.Parse(urdf_xml.c_str());
  if (document.Error()) {
    throw InputError(source_name + ":" + std::to_string(document.ErrorRow()) + ":" +
                     std::to_string(document.ErrorCol()) +
                     ": malformed XML: " + document.ErrorDesc());
  }
  const TiXmlElement* robot = document.RootElement();
  if (const std::string unclosed = UnclosedMarkup(urdf_xml, &line); !unclosed.empty())
    throw InputError(source_name + ":" + std::to_string(line) + ": " + unclosed);
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    throw InputError(source_name + ": the root element must be <robot>, got <" +
                     (robot == nullptr ? std::string() : std::string(robot->Value())) + ">");
  }
  const std::string robot_name = Attribute(robot, "name");

  // links and joints by name, before urdfdom (whose messages do not name the file)
  Problems problems(source_name);
  std::set<std::string> link_names;
  CheckTreeElements(robot, robot_name, &link_names, &problems);
  problems.ThrowIfAny();

  // the kinematic tree by urdfdom
  CapturedUrdfdomLog log;
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(urdf_xml);
  const std::string urdfdom_says = log.Take();
  if (urdf_model == nullptr || urdf_model->getRoot() == nullptr) {
    throw InputError(source_name + ": urdfdom rejected robot " + Quoted(robot_name) + ": " +
                     (urdfdom_says.empty() ? "no reason given" : urdfdom_says));
  }

  RobotModel model;
  model.name = urdf_model->getName();
  model.source_name = source_name;
  model.root_link = urdf_model->getRoot()->name;
  AddSubtree(*urdf_model->getRoot(), Eigen::Isometry3d::Identity(), &model);

  // the cameras from the <sensor> elements
  std::set<std::string> sensor_names;
  for (const TiXmlElement* element = robot->FirstChildElement("sensor"); element != nullptr;
       element = element->NextSiblingElement("sensor")) {
    CameraSpec camera;
    if (!ParseCameraSensor(element, robot_name, link_names, config, &log, &problems, &camera)) {
      continue;
    }
    if (!sensor_names.insert(camera.name).second) {
      problems.Add(element, "sensor " + Quoted(camera.name) + " is defined twice");
      continue;
    }
    camera.X_BC = model.Link(camera.link).X_BL * camera.X_LC;
    model.cameras.push_back(camera);
  }
  problems.ThrowIfAny();
  return model;
}

RobotModel LoadRobotModelFile(const std::string& path, const RobotLoadConfig& config) {
  return LoadRobotModel(ReadFile(path), path, config);
}

RobotModel LoadDefaultRobotModel() {
  return LoadRobotModel(DefaultRobotUrdf(), DefaultRobotUrdfName());
}

}  // namespace ldt::robot
