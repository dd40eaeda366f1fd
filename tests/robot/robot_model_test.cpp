#include "robot/robot_model.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/error.h"
#include "robot/default_robot_urdf.h"

namespace ldt::robot {
namespace {

// yaw of the camera's forward axis (+x of frame C) in the base frame (rad)
double ForwardYaw(const CameraSpec& camera) {
  const Eigen::Vector3d forward = camera.X_BC.linear().col(0);
  return std::atan2(forward.y(), forward.x());
}

TEST(RobotModelTest, DefaultRobotHasFourCamerasOnePerSide) {
  const RobotModel robot = LoadDefaultRobotModel();
  EXPECT_EQ(robot.name, "service_robot");
  EXPECT_EQ(robot.root_link, "base_footprint");
  ASSERT_EQ(robot.CameraNames(), (std::vector<std::string>{"front", "left", "back", "right"}));
  const std::vector<double> yaw_deg = {0.0, 90.0, 180.0, -90.0};
  for (size_t i = 0; i < robot.cameras.size(); ++i) {
    const CameraSpec& camera = robot.cameras[i];
    SCOPED_TRACE(camera.name);
    EXPECT_EQ(camera.link, "cam_" + camera.name + "_link");
    EXPECT_NEAR(camera.X_BC.translation().z(), 1.2, 1e-9);
    EXPECT_NEAR(camera.X_BC.translation().head<2>().norm(), 0.11, 1e-9);
    // forward (x), left (y) and up (z) axes: level, yaw per side
    double yaw = ForwardYaw(camera) * 180.0 / M_PI;
    if (yaw_deg[i] == 180.0 && yaw < 0) yaw += 360.0;
    EXPECT_NEAR(yaw, yaw_deg[i], 1e-9);
    EXPECT_NEAR(camera.X_BC.linear().col(2).z(), 1.0, 1e-12);
    // the camera sits on its forward axis from the mast, so it looks away from the robot
    EXPECT_NEAR(
        camera.X_BC.translation().head<2>().normalized().dot(camera.X_BC.linear().col(0).head<2>()),
        1.0, 1e-12);
    EXPECT_EQ(camera.width, 640);
    EXPECT_EQ(camera.height, 480);
    EXPECT_DOUBLE_EQ(camera.rate_hz, 30.0);
    EXPECT_DOUBLE_EQ(camera.near, 0.05);
    EXPECT_DOUBLE_EQ(camera.far, 30.0);
  }
}

TEST(RobotModelTest, IntrinsicsOfTheDefaultCameras) {
  const RobotModel robot = LoadDefaultRobotModel();
  const CameraSpec& front = robot.Camera("front");
  EXPECT_NEAR(front.hfov, M_PI / 2.0, 1e-12);
  EXPECT_NEAR(front.fx, 320.0, 1e-9);
  EXPECT_NEAR(front.fy, 320.0, 1e-9);
  EXPECT_DOUBLE_EQ(front.cx, 320.0);
  EXPECT_DOUBLE_EQ(front.cy, 240.0);
  EXPECT_NEAR(front.fovy_deg, 2.0 * std::atan(0.75) * 180.0 / M_PI, 1e-9);
  // the optical frame: z forward (= C's x), x right (= -C's y), y down (= -C's z)
  const Eigen::Isometry3d X_BO = front.X_BO();
  EXPECT_TRUE(X_BO.linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(X_BO.linear().col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(X_BO.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(RobotModelTest, LinksAndJointsComposeThroughTheTree) {
  const RobotModel robot = LoadDefaultRobotModel();
  EXPECT_EQ(robot.links.size(), 8u);
  EXPECT_EQ(robot.joints.size(), 7u);
  EXPECT_EQ(robot.links.front().name, "base_footprint");
  EXPECT_NEAR(robot.Link("head_link").X_BL.translation().z(), 1.2, 1e-12);
  const LinkSpec& base = robot.Link("base_link");
  ASSERT_FALSE(base.visuals.empty());
  EXPECT_EQ(base.visuals[0].geometry.type, Geometry::Type::kCylinder);
  EXPECT_DOUBLE_EQ(base.visuals[0].geometry.radius, 0.25);
  EXPECT_EQ(base.visuals[0].material, "base_grey");
  EXPECT_NEAR(base.visuals[0].rgba[0], 0.25, 1e-12);
  EXPECT_EQ(base.collisions.size(), 1u);
  for (const JointSpec& joint : robot.joints) EXPECT_EQ(joint.type, "fixed") << joint.name;
  EXPECT_THROW(robot.Camera("top"), InputError);
}

TEST(RobotModelTest, EmbeddedUrdfIsTheSourceFile) {
  const std::string path = std::string(LDTRACK_SOURCE_DIR) + "/robot/urdf/service_robot.urdf";
  const RobotModel from_file = LoadRobotModelFile(path);
  EXPECT_EQ(from_file.source_name, path);
  EXPECT_EQ(from_file.CameraNames(), LoadDefaultRobotModel().CameraNames());
  EXPECT_NE(DefaultRobotUrdf().find("<robot name=\"service_robot\">"), std::string::npos);
}

// a one-camera robot with the sensor element's parts replaceable
std::string TestUrdf(const std::string& parent_link = "cam_link",
                     const std::string& image =
                         "width=\"640\" height=\"480\" format=\"R8G8B8\" "
                         "hfov=\"1.5708\" near=\"0.05\" far=\"30\"",
                     const std::string& joint_parent = "base") {
  return "<robot name=\"tiny\">\n"
         "  <link name=\"base\"/>\n"
         "  <link name=\"cam_link\"/>\n"
         "  <joint name=\"cam_joint\" type=\"fixed\">\n"
         "    <parent link=\"" +
         joint_parent +
         "\"/><child link=\"cam_link\"/>\n"
         "    <origin xyz=\"0.1 0 1\" rpy=\"0 0 0\"/>\n"
         "  </joint>\n"
         "  <sensor name=\"cam_x\" parent_link_name=\"" +
         parent_link +
         "\">\n"
         "    <origin xyz=\"0 0 0\" rpy=\"-1.5707963267948966 0 -1.5707963267948966\"/>\n"
         "    <camera><image " +
         image +
         "/></camera>\n"
         "  </sensor>\n"
         "</robot>\n";
}

std::string LoadError(const std::string& xml) {
  try {
    LoadRobotModel(xml, "tiny.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotModelTest, TestUrdfLoadsWithDefaultRate) {
  const RobotModel robot = LoadRobotModel(TestUrdf(), "tiny.urdf");
  ASSERT_EQ(robot.cameras.size(), 1u);
  EXPECT_DOUBLE_EQ(robot.cameras[0].rate_hz, 30.0);
  EXPECT_TRUE(robot.cameras[0].X_BC.translation().isApprox(Eigen::Vector3d(0.1, 0, 1)));
  EXPECT_TRUE(robot.cameras[0].X_BC.linear().isIdentity(1e-12));
}

TEST(RobotModelTest, SensorOnAMissingLinkNamesTheSensor) {
  EXPECT_EQ(LoadError(TestUrdf("foo")),
            "tiny.urdf:8: sensor \"cam_x\": parent_link_name \"foo\" is not a link of robot "
            "\"tiny\"");
}

TEST(RobotModelTest, ZeroImageSizeIsRejected) {
  EXPECT_EQ(LoadError(TestUrdf("cam_link",
                               "width=\"0\" height=\"480\" format=\"R8G8B8\" "
                               "hfov=\"1.5708\" near=\"0.05\" far=\"30\"")),
            "tiny.urdf:10: sensor \"cam_x\": image width must be a positive integer (px), got "
            "\"0\"");
  EXPECT_NE(LoadError(TestUrdf("cam_link",
                               "width=\"640\" height=\"-5\" format=\"R8G8B8\" "
                               "hfov=\"1.5708\" near=\"0.05\" far=\"30\""))
                .find("image height must be a positive integer (px), got \"-5\""),
            std::string::npos);
}

TEST(RobotModelTest, FieldOfViewOutsideZeroToPiIsRejected) {
  EXPECT_EQ(LoadError(TestUrdf("cam_link",
                               "width=\"640\" height=\"480\" format=\"R8G8B8\" "
                               "hfov=\"0\" near=\"0.05\" far=\"30\"")),
            "tiny.urdf:10: sensor \"cam_x\": hfov must be in (0, pi) rad, got 0");
  EXPECT_NE(LoadError(TestUrdf("cam_link",
                               "width=\"640\" height=\"480\" format=\"R8G8B8\" "
                               "hfov=\"-1\" near=\"0.05\" far=\"30\""))
                .find("hfov must be in (0, pi) rad, got -1"),
            std::string::npos);
  EXPECT_NE(LoadError(TestUrdf("cam_link",
                               "width=\"640\" height=\"480\" format=\"R8G8B8\" "
                               "hfov=\"3.2\" near=\"0.05\" far=\"30\""))
                .find("hfov must be in (0, pi) rad, got 3.2"),
            std::string::npos);
}

TEST(RobotModelTest, NearBeyondFarIsRejected) {
  EXPECT_NE(LoadError(TestUrdf("cam_link",
                               "width=\"640\" height=\"480\" format=\"R8G8B8\" "
                               "hfov=\"1.5\" near=\"30\" far=\"0.05\""))
                .find("sensor \"cam_x\": near (30 m) must be less than far (0.05 m)"),
            std::string::npos);
}

TEST(RobotModelTest, MissingCameraAttributesAreReportedWithUrdfdomsReason) {
  const std::string message =
      LoadError(TestUrdf("cam_link", "width=\"640\" height=\"480\" format=\"R8G8B8\""));
  EXPECT_NE(message.find("tiny.urdf:8: sensor \"cam_x\": not a valid camera sensor"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("urdfdom: Camera sensor needs an image hfov attribute"), std::string::npos)
      << message;
}

TEST(RobotModelTest, JointWithUnknownParentNamesTheJoint) {
  EXPECT_EQ(LoadError(TestUrdf("cam_link",
                               "width=\"640\" height=\"480\" format=\"R8G8B8\" hfov=\"1.5708\" "
                               "near=\"0.05\" far=\"30\"",
                               "chassis")),
            "tiny.urdf:4: joint \"cam_joint\": parent link \"chassis\" is not a link of robot "
            "\"tiny\"");
}

TEST(RobotModelTest, MalformedXmlNamesTheFile) {
  const std::string message = LoadError("<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  EXPECT_EQ(message.rfind("tiny.urdf:", 0), 0u) << message;
  EXPECT_NE(message.find("malformed XML"), std::string::npos) << message;
  EXPECT_EQ(LoadError("<model name=\"r\"/>"),
            "tiny.urdf: the root element must be <robot>, got <model>");
}

// issue 13, case 1: j1 a->b, j2 b->c, j3 c->b made AddSubtree recurse until the stack overflowed
TEST(RobotModelTest, LinkWithTwoParentJointsIsRefused) {
  const std::string xml =
      "<robot name=\"loop\">\n"
      "  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
      "  <joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "  <joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"
      "  <joint name=\"j3\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>\n"
      "</robot>\n";
  EXPECT_EQ(LoadError(xml),
            "tiny.urdf:5: link \"b\" has two parent joints (\"j1\" and \"j3\"): the links of a "
            "URDF form a tree");
}

// found by tests/fuzz/urdf_fuzzer: a joint from a link to itself, or a loop of joints, gives every
// link one parent; urdfdom accepted it and never freed the model
TEST(RobotModelTest, LoopsOfJointsAreRefused) {
  EXPECT_EQ(LoadError("<robot name=\"self\">\n  <link name=\"a\"/><link name=\"b\"/>\n"
                      "  <joint name=\"j\" type=\"fixed\"><parent link=\"b\"/><child link=\"b\"/>"
                      "</joint>\n</robot>\n"),
            "tiny.urdf:3: joint \"j\": parent and child are the same link \"b\"");
  EXPECT_EQ(
      LoadError("<robot name=\"loop\">\n  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
                "  <joint name=\"j1\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/>"
                "</joint>\n"
                "  <joint name=\"j2\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/>"
                "</joint>\n</robot>\n"),
      "tiny.urdf:4: joint \"j2\" closes a loop of joints through link \"b\": the links of a "
      "URDF form a tree");
}

// found by tests/fuzz/urdf_fuzzer: TinyXML read past the end of the text after a truncated UTF-8
// sequence (heap-buffer-overflow); the loader refuses text that is not UTF-8 before parsing
TEST(RobotModelTest, TextThatIsNotUtf8IsRefusedBeforeParsing) {
  EXPECT_EQ(LoadError("<robot name=\"r\">\n<link name=\"a\"/><color rg\xF4\xF4"),
            "tiny.urdf:2: not UTF-8 text (byte 0xF4 at offset 42)");
  EXPECT_EQ(LoadRobotModel("<robot name=\"r\"><!-- caf\xC3\xA9 --><link name=\"a\"/></robot>",
                           "tiny.urdf")
                .links.size(),
            1u);
}

// issue 13, case 2: 200,000 nested elements overflowed TinyXML's recursive parser
TEST(RobotModelTest, DeeplyNestedXmlIsRefusedBeforeParsing) {
  std::string xml = "<robot name=\"deep\">\n";
  for (int i = 0; i < 200000; ++i) xml += "<a>";
  for (int i = 0; i < 200000; ++i) xml += "</a>";
  xml += "\n</robot>\n";
  EXPECT_EQ(LoadError(xml),
            "tiny.urdf:2: elements nested deeper than 100 levels (a URDF needs about 5)");
  int line = 0;
  EXPECT_EQ(ElementNestingDepth("<r>\n<!-- <x><y> -->\n<a/><b><c></c></b></r>", 100, &line), 3);
  EXPECT_EQ(ElementNestingDepth("<?xml version=\"1.0\"?><r><![CDATA[<<<]]></r>", 100, &line), 1);
}

// issue 13, case 12: 100000 x 100000 threw bad_alloc, 4294967297 wrapped to 1
TEST(RobotModelTest, CameraImageSizesAreBoundedAndParsedExactly) {
  const auto image = [](const std::string& width) {
    return "width=\"" + width +
           "\" height=\"480\" format=\"R8G8B8\" hfov=\"1.5708\" near=\"0.05\" far=\"30\"";
  };
  EXPECT_EQ(LoadError(TestUrdf("cam_link", image("100000"))),
            "tiny.urdf:10: sensor \"cam_x\": image width must be at most 8192 px, got 100000");
  EXPECT_EQ(LoadError(TestUrdf("cam_link", image("4294967297"))),
            "tiny.urdf:10: sensor \"cam_x\": image width must be at most 8192 px, got 4294967297");
  EXPECT_EQ(LoadError(TestUrdf("cam_link", image("640px"))),
            "tiny.urdf:10: sensor \"cam_x\": image width must be a positive integer (px), got "
            "\"640px\"");
  EXPECT_EQ(LoadRobotModel(TestUrdf("cam_link", image("8192")), "tiny.urdf").cameras[0].width,
            8192);
}

// issue 13, accepted without a word: sizes that are not positive finite numbers
TEST(RobotModelTest, ShapeSizesMustBePositiveFiniteNumbers) {
  const auto robot = [](const std::string& geometry) {
    return "<robot name=\"r\">\n  <link name=\"base\"><visual><geometry>" + geometry +
           "</geometry></visual></link>\n</robot>\n";
  };
  EXPECT_EQ(LoadError(robot("<sphere radius=\"nan\"/>")),
            "tiny.urdf:2: link \"base\": visual sphere radius=\"nan\" must be a positive finite "
            "number");
  EXPECT_EQ(LoadError(robot("<box size=\"1 -2 1\"/>")),
            "tiny.urdf:2: link \"base\": visual box size=\"1 -2 1\" must be 3 positive finite "
            "numbers");
  EXPECT_EQ(LoadError(robot("<cylinder radius=\"0.1\" length=\"inf\"/>")),
            "tiny.urdf:2: link \"base\": visual cylinder length=\"inf\" must be a positive finite "
            "number");
  EXPECT_EQ(LoadRobotModel(robot("<sphere radius=\"0.5\"/>"), "tiny.urdf").links.size(), 1u);
}

// issue 13, unclear messages: an unclosed comment or DOCTYPE swallowed the file ("the root element
// must be <robot>, got <>")
TEST(RobotModelTest, UnclosedCommentOrDoctypeIsNamedWithItsLine) {
  EXPECT_EQ(LoadError("<robot name=\"r\"><link name=\"a\"/></robot>\n<!-- trailing\n"),
            "tiny.urdf:2: comment <!-- is never closed with -->");
  EXPECT_EQ(LoadError("<!DOCTYPE robot\n<robot name=\"r\"><link name=\"a\"/></robot>\n"),
            "tiny.urdf:1: <!DOCTYPE is not closed with > before the next element");
}

TEST(RobotModelTest, MissingFileNamesThePath) {
  try {
    LoadRobotModelFile("/nonexistent/robot.urdf");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/robot.urdf:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace ldt::robot
