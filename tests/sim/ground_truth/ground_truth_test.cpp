// Ground truth read off real renders: projection, full vs visible box, occlusion, truncation.
#include "sim/ground_truth/ground_truth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot/robot_model.h"
#include "sim/humanoid/humanoid_body.h"
#include "sim/simulation.h"

namespace ldt::sim {
namespace {

// a crowd whose agents stand where the test puts them
class ScriptedCrowd : public CrowdModel {
 public:
  explicit ScriptedCrowd(std::vector<AgentState> agents) : agents_(std::move(agents)) {}
  void Step(double, const RobotFloorState&) override {}
  const std::vector<AgentState>& Agents() const override { return agents_; }

 private:
  std::vector<AgentState> agents_;
};

// a lit floor and, optionally, one box occluder (centre x, y; half sizes)
scenes::SceneDescription TestScene(bool with_box, double box_y) {
  scenes::SceneDescription s;
  s.name = "test";
  s.worldbody_mjcf =
      "<geom name=\"scene_floor\" type=\"plane\" size=\"20 20 0.1\" rgba=\"0.5 0.5 0.5 1\"/>";
  if (with_box) {
    s.worldbody_mjcf += "<geom name=\"scene_box\" type=\"box\" pos=\"3 " + std::to_string(box_y) +
                        " 1.2\" size=\"0.05 0.5 1.2\" rgba=\"0.6 0.3 0.1 1\"/>";
  }
  scenes::SceneLight light;
  light.name = "scene_light";
  light.directional = true;
  light.pos[2] = 5;
  s.lights.push_back(light);
  return s;
}

AgentState StandingAt(int id, double x, double y) {
  AgentState a;
  a.id = id;
  a.x = x;
  a.y = y;
  a.yaw = M_PI;  // facing the robot
  a.pose = PoseState::kStand;
  return a;
}

std::unique_ptr<Simulation> MakeSim(const scenes::SceneDescription& scene,
                                    std::vector<AgentState> agents) {
  WorldSpec w;
  w.scene = scene;
  w.robot = robot::LoadDefaultRobotModel();
  for (const auto& a : agents) {
    PersonSpec p;
    p.id = a.id;
    w.people.push_back(p);
  }
  robot::BaseMotionSpec still;  // robot at the origin facing +x
  return std::make_unique<Simulation>(w, still, std::make_unique<ScriptedCrowd>(agents), 30.0,
                                      std::vector<std::string>{"front"}, nullptr);
}

TEST(GroundTruth, UnoccludedPersonIsOneObjectCentredInTheFrontCamera) {
  auto sim = MakeSim(TestScene(false, 0), {StandingAt(1, 4.0, 0.0)});
  const auto frames = sim->RenderCameras();
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].people.size(), 1u);  // many geoms, one person
  EXPECT_GT(sim->world().people[0].geoms.size(), 10u);
  const PersonTruth& t = frames[0].people[0];
  EXPECT_EQ(t.id, 1);
  EXPECT_NEAR(0.5 * (t.full_box.x1 + t.full_box.x2), 320.0, 6.0);
  EXPECT_GT(t.visibility, 0.97);
  EXPECT_EQ(t.occluder, Occluder::kNone);
  // the visible box from pixels agrees with the projected box within a few pixels
  EXPECT_NEAR(t.visible_box.x1, t.full_box.x1, 4.0);
  EXPECT_NEAR(t.visible_box.x2, t.full_box.x2, 4.0);
  EXPECT_NEAR(t.visible_box.y1, t.full_box.y1, 4.0);
  EXPECT_NEAR(t.visible_box.y2, t.full_box.y2, 4.0);
  // height: a 1.75 m person at 4 m with fy = 320 spans about 140 px
  EXPECT_NEAR(t.full_box.Height(), 320.0 * 1.75 / 4.0, 15.0);
  EXPECT_NEAR(t.distance_m, 4.0 - 0.11, 0.2);
}

TEST(GroundTruth, WorldPointProjectsToTheRenderedPixel) {
  auto sim = MakeSim(TestScene(false, 0), {StandingAt(1, 5.0, 1.0)});
  const auto frames = sim->RenderCameras();
  const CameraView& view = frames[0].view;
  // the head centre of person 1 lands where the head geom is drawn
  const mjModel* m = sim->world().model.get();
  const int head = mj_name2id(m, mjOBJ_GEOM, "p1_head");
  ASSERT_GE(head, 0);
  const Eigen::Vector3d p(sim->world().data->geom_xpos + 3 * head);
  double depth = 0;
  const Eigen::Vector2d uv = view.Project(p, &depth);
  EXPECT_GT(depth, 4.5);
  const int drawn = frames[0].images.geom_id.at<int>(int(uv.y()), int(uv.x()));
  EXPECT_EQ(drawn, head);
  // and the robot's own projection agrees with the MuJoCo camera
  const robot::RobotModel robot = robot::LoadDefaultRobotModel();
  const robot::CameraSpec& cam = robot.Camera("front");
  double robot_depth = 0;
  const Eigen::Vector2d uv2 = robot::ProjectToPixel(cam, cam.X_BC, p, &robot_depth);
  EXPECT_NEAR(uv2.x(), uv.x(), 1e-6);
  EXPECT_NEAR(uv2.y(), uv.y(), 1e-6);
  EXPECT_NEAR(robot_depth, depth, 1e-6);
}

TEST(GroundTruth, PersonHalfBehindABoxHasHalfVisibleBoxAndVisibility) {
  // the board covers y in [0, 1] at x = 3: the person at y = 0 (4 m away) is cut in half
  auto sim = MakeSim(TestScene(true, 0.5), {StandingAt(1, 4.0, 0.0)});
  const auto frames = sim->RenderCameras();
  ASSERT_EQ(frames[0].people.size(), 1u);
  const PersonTruth& t = frames[0].people[0];
  EXPECT_NEAR(t.visible_box.Width() / t.full_box.Width(), 0.5, 0.15);
  EXPECT_NEAR(t.visible_box.Height(), t.full_box.Height(), 6.0);
  EXPECT_NEAR(t.visibility, 0.5, 0.15);
  EXPECT_EQ(t.occluder, Occluder::kScene);
}

TEST(GroundTruth, PersonBehindAnotherIsOccludedByThatPerson) {
  auto sim = MakeSim(TestScene(false, 0), {StandingAt(1, 3.0, 0.0), StandingAt(2, 6.0, 0.05)});
  const auto frames = sim->RenderCameras();
  ASSERT_EQ(frames[0].people.size(), 2u);
  const PersonTruth& back = frames[0].people[1];
  EXPECT_EQ(back.id, 2);
  EXPECT_LT(back.visibility, 0.5);
  EXPECT_EQ(back.occluder, Occluder::kPerson);
  EXPECT_EQ(back.occluder_person, 1);
}

TEST(GroundTruth, ImageBorderTruncatesAndPeopleBehindAreAbsent) {
  // 45 degrees to the left at 4 m: the front camera's left image border cuts through the person;
  // person 2 is behind the robot and absent for the front camera
  auto sim = MakeSim(TestScene(false, 0), {StandingAt(1, 3.0, 3.0), StandingAt(2, -4.0, 0.0)});
  const auto frames = sim->RenderCameras();
  ASSERT_EQ(frames[0].people.size(), 1u);
  const PersonTruth& t = frames[0].people[0];
  EXPECT_EQ(t.id, 1);
  EXPECT_DOUBLE_EQ(t.full_box.x1, 0.0);
  EXPECT_GT(t.truncated, 0.25);
  EXPECT_LT(t.visibility, 0.75);
  EXPECT_EQ(t.occluder, Occluder::kBorder);
}

TEST(GroundTruth, PersonBesideTheCameraIsAbsentNotAWholeImageBox) {
  // pelvis 0.12 m ahead of the front camera's plane, 0.6 m to the side: mostly beside the camera
  auto sim = MakeSim(TestScene(false, 0), {StandingAt(1, 0.23, 0.6), StandingAt(2, 5.0, 0.0)});
  const auto frames = sim->RenderCameras();
  ASSERT_EQ(frames[0].people.size(), 1u);
  EXPECT_EQ(frames[0].people[0].id, 2);
}

TEST(GroundTruth, RendersAreDeterministic) {
  auto a = MakeSim(TestScene(true, 0.5), {StandingAt(1, 4.0, 0.0)});
  auto b = MakeSim(TestScene(true, 0.5), {StandingAt(1, 4.0, 0.0)});
  const auto fa = a->RenderCameras();
  const auto fb = b->RenderCameras();
  EXPECT_EQ(cv::norm(fa[0].images.bgr, fb[0].images.bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(fa[0].people[0].visibility, fb[0].people[0].visibility);
}

TEST(GroundTruth, SittingPersonHasAShorterBox) {
  AgentState standing = StandingAt(1, 4.0, 0.0);
  AgentState sitting = StandingAt(1, 4.0, 0.0);
  standing.yaw = sitting.yaw = M_PI / 2;  // side view: knees do not come toward the camera
  sitting.pose = PoseState::kSit;
  sitting.pose_time = 5.0;
  const double h_stand =
      MakeSim(TestScene(false, 0), {standing})->RenderCameras()[0].people[0].full_box.Height();
  const double h_sit =
      MakeSim(TestScene(false, 0), {sitting})->RenderCameras()[0].people[0].full_box.Height();
  EXPECT_LT(h_sit, 0.85 * h_stand);
}

}  // namespace
}  // namespace ldt::sim
