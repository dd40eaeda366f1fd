// Tests of the social force crowd model: no interpenetration in a dense room, goals reached,
// determinism, scripted behaviours (sit, converse, groups, follow, bend, present, timing, loop),
// gait phase, and the error messages for bad scripts and configs.
#include "sim/crowd/social_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/math_constants.h"
#include "sim/crowd/floor_geometry.h"

namespace ldt::sim {
namespace {

constexpr double kDt = 1.0 / 30.0;

scenes::Footprint Wall(double cx, double cy, double hl, double hw) {
  scenes::Footprint f;
  f.center_x = cx;
  f.center_y = cy;
  f.half_length = hl;
  f.half_width = hw;
  f.height = 3;
  f.kind = "wall";
  return f;
}

// a closed 6 m x 6 m room (x, y in [0, 6]) with a region in each corner
scenes::SceneDescription DenseRoom() {
  scenes::SceneDescription scene;
  scene.name = "dense_room";
  scene.bounds = scenes::Region{"bounds", 0, 0, 6, 6};
  scene.obstacles = {Wall(3, -0.1, 3.2, 0.1), Wall(3, 6.1, 3.2, 0.1), Wall(-0.1, 3, 0.1, 3.2),
                     Wall(6.1, 3, 0.1, 3.2)};
  scene.regions = {{"sw", 0.4, 0.4, 2.6, 2.6},
                   {"se", 3.4, 0.4, 5.6, 2.6},
                   {"nw", 0.4, 3.4, 2.6, 5.6},
                   {"ne", 3.4, 3.4, 5.6, 5.6}};
  return scene;
}

PeopleGroupSpec Group(int count, const std::string& spawn, const std::string& goal) {
  PeopleGroupSpec g;
  g.count = count;
  g.spawn_region = spawn;
  g.goal_region = goal;
  return g;
}

double MinPairDistance(const std::vector<AgentState>& agents) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < agents.size(); ++i) {
    for (size_t j = i + 1; j < agents.size(); ++j) {
      if (!agents[i].present || !agents[j].present) continue;
      best = std::min(best, std::hypot(agents[i].x - agents[j].x, agents[i].y - agents[j].y));
    }
  }
  return best;
}

RobotFloorState FarRobot() {
  RobotFloorState robot;
  robot.x = 1000;
  robot.y = 1000;
  return robot;
}

TEST(SocialForce, DenseRoomHasNoInterpenetration) {
  // 40 people in 36 m^2, four groups crossing to the opposite corners and staying there
  CrowdSpec spec;
  for (const auto& [from, to] : {std::pair{"sw", "ne"}, {"ne", "sw"}, {"se", "nw"}, {"nw", "se"}}) {
    PeopleGroupSpec g = Group(10, from, to);
    g.leave_at_end = false;
    spec.groups.push_back(g);
  }
  const scenes::SceneDescription room = DenseRoom();
  SocialForceModel model(spec, room, 42);
  const double tolerance = 0.1;  // m of overlap allowed between two bodies of radius 0.3 m
  double worst_pair = std::numeric_limits<double>::infinity(), worst_wall = 1.0;
  for (int frame = 0; frame < 60 * 30; ++frame) {
    model.Step(kDt, FarRobot());
    worst_pair = std::min(worst_pair, MinPairDistance(model.Agents()));
    for (const AgentState& a : model.Agents()) {
      for (const scenes::Footprint& w : room.obstacles) {
        worst_wall = std::min(worst_wall, DistanceToFootprint(w, a.x, a.y));
      }
    }
  }
  EXPECT_GE(worst_pair, 0.6 - tolerance);
  EXPECT_GE(worst_wall, 0.3 - tolerance);
  // and most have crossed the room: centre of each group in its goal half
  int crossed = 0;
  for (const AgentState& a : model.Agents()) {
    const scenes::Region& goal = room.regions[a.group_index == 0   ? 3
                                              : a.group_index == 1 ? 0
                                              : a.group_index == 2 ? 2
                                                                   : 1];
    crossed += a.x > goal.min_x - 1.0 && a.x < goal.max_x + 1.0 && a.y > goal.min_y - 1.0 &&
               a.y < goal.max_y + 1.0;
  }
  EXPECT_GE(crossed, 36);
}

TEST(SocialForce, WalkersReachTheirGoalsAndLeave) {
  const scenes::SceneDescription corridor = scenes::BuildScene("corridor", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec east = Group(10, "spawn_west", "goal_east");
  east.spawn_interval = 0.8;
  PeopleGroupSpec west = Group(10, "spawn_east", "goal_west");
  west.spawn_interval = 0.8;
  spec.groups = {east, west};
  SocialForceModel model(spec, corridor, 7);
  std::vector<AgentState> last = model.Agents();
  std::vector<bool> left(20, false);
  for (int frame = 0; frame < 60 * 30; ++frame) {
    model.Step(kDt, FarRobot());
    for (size_t i = 0; i < 20; ++i) {
      if (last[i].present && !model.Agents()[i].present) {
        left[i] = true;
        // it left from inside (or right at) its goal region
        const scenes::Region& goal =
            scenes::FindRegion(corridor, i < 10 ? "goal_east" : "goal_west");
        EXPECT_GT(last[i].x, goal.min_x - 0.5) << i;
        EXPECT_LT(last[i].x, goal.max_x + 0.5) << i;
      }
    }
    last = model.Agents();
  }
  for (size_t i = 0; i < 20; ++i) EXPECT_TRUE(left[i]) << "agent " << i + 1 << " never arrived";
}

TEST(SocialForce, SameSeedSameTrajectories) {
  const scenes::SceneDescription room =
      scenes::BuildScene("furniture_room", scenes::SceneOptions{});
  CrowdSpec spec;
  spec.groups = {Group(6, "spawn_west", "goal_east"), Group(6, "spawn_east", "goal_door")};
  PeopleGroupSpec sit;
  sit.count = 3;
  sit.spawn_region = "spawn_door";
  sit.behaviour = Behaviour::kSit;
  spec.groups.push_back(sit);
  SocialForceModel a(spec, room, 99), b(spec, room, 99), c(spec, room, 100);
  bool differs = false;
  for (int frame = 0; frame < 300; ++frame) {
    a.Step(kDt, FarRobot());
    b.Step(kDt, FarRobot());
    c.Step(kDt, FarRobot());
    for (size_t i = 0; i < a.Agents().size(); ++i) {
      ASSERT_EQ(a.Agents()[i].x, b.Agents()[i].x);
      ASSERT_EQ(a.Agents()[i].y, b.Agents()[i].y);
      ASSERT_EQ(a.Agents()[i].yaw, b.Agents()[i].yaw);
      ASSERT_EQ(a.Agents()[i].pose, b.Agents()[i].pose);
      ASSERT_EQ(a.Agents()[i].gait_phase, b.Agents()[i].gait_phase);
      differs |= a.Agents()[i].x != c.Agents()[i].x;
    }
  }
  EXPECT_TRUE(differs);
}

TEST(SocialForce, SittersEndOnSeatsSitting) {
  const scenes::SceneDescription room =
      scenes::BuildScene("furniture_room", scenes::SceneOptions{3, true});
  CrowdSpec spec;
  PeopleGroupSpec sit;
  sit.count = 5;
  sit.spawn_region = "spawn_door";
  sit.spawn_interval = 1.0;
  sit.behaviour = Behaviour::kSit;
  sit.action_duration = 1000;
  spec.groups = {sit};
  SocialForceModel model(spec, room, 5);
  for (int frame = 0; frame < 40 * 30; ++frame) model.Step(kDt, FarRobot());
  std::vector<bool> used(room.seats.size(), false);
  for (const AgentState& a : model.Agents()) {
    SCOPED_TRACE(a.id);
    ASSERT_TRUE(a.present);
    EXPECT_EQ(a.pose, PoseState::kSit);
    // on exactly one seat, facing its way
    int seat = -1;
    for (size_t k = 0; k < room.seats.size(); ++k) {
      if (std::hypot(room.seats[k].x - a.x, room.seats[k].y - a.y) < 1e-6)
        seat = static_cast<int>(k);
    }
    ASSERT_GE(seat, 0);
    EXPECT_FALSE(used[seat]);
    used[seat] = true;
    EXPECT_LT(std::abs(std::remainder(a.yaw - room.seats[seat].yaw, 2 * kPi)), 0.05);
    EXPECT_DOUBLE_EQ(a.seat_height, room.seats[seat].height);
    EXPECT_NEAR(a.vx, 0.0, 1e-9);
  }
}

TEST(SocialForce, EveryRegionReachesEveryOther) {
  // one walker per ordered region pair (every fifth region in the big poster room) arrives and
  // leaves within 90 s: routes exist through every scene's doorways and furniture
  for (const std::string& name : scenes::SceneNames()) {
    SCOPED_TRACE(name);
    const scenes::SceneDescription scene = scenes::BuildScene(name, scenes::SceneOptions{2, true});
    const size_t stride = scene.regions.size() > 12 ? 5 : 1;
    for (size_t a = 0; a < scene.regions.size(); a += stride) {
      for (size_t b = 0; b < scene.regions.size(); b += stride) {
        if (a == b) continue;
        CrowdSpec spec;
        spec.groups = {Group(1, scene.regions[a].name, scene.regions[b].name)};
        SocialForceModel model(spec, scene, 1);
        for (int frame = 0; frame < 90 * 30 && model.Agents()[0].present; ++frame)
          model.Step(kDt, FarRobot());
        EXPECT_FALSE(model.Agents()[0].present)
            << scene.regions[a].name << " -> " << scene.regions[b].name;
      }
    }
  }
}

TEST(SocialForce, ConferenceSittersFindDistinctSeats) {
  const scenes::SceneDescription floor =
      scenes::BuildScene("conference_floor", scenes::SceneOptions{4, true});
  CrowdSpec spec;
  PeopleGroupSpec sit;
  sit.count = 12;
  sit.spawn_region = "entrance";
  sit.spawn_interval = 0.7;
  sit.behaviour = Behaviour::kSit;
  sit.action_duration = 1000;
  spec.groups = {sit};
  SocialForceModel model(spec, floor, 21);
  for (int frame = 0; frame < 60 * 30; ++frame) model.Step(kDt, FarRobot());
  int sitting = 0;
  for (const AgentState& a : model.Agents()) sitting += a.pose == PoseState::kSit;
  EXPECT_EQ(sitting, 12);
}

TEST(SocialForce, SitThenStandUpAndLeave) {
  const scenes::SceneDescription room =
      scenes::BuildScene("furniture_room", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec sit;
  sit.count = 1;
  sit.spawn_region = "spawn_door";
  sit.behaviour = Behaviour::kSit;
  sit.action_duration = 3.0;
  spec.groups = {sit};
  SocialForceModel model(spec, room, 1);
  std::vector<PoseState> sequence;
  for (int frame = 0; frame < 60 * 30 && model.Agents()[0].present; ++frame) {
    model.Step(kDt, FarRobot());
    const PoseState pose = model.Agents()[0].pose;
    if (sequence.empty() || sequence.back() != pose) sequence.push_back(pose);
  }
  EXPECT_FALSE(model.Agents()[0].present) << "it went back to the door and left";
  const std::vector<PoseState> expected = {PoseState::kWalk, PoseState::kSit, PoseState::kStand,
                                           PoseState::kWalk};
  ASSERT_GE(sequence.size(), 4u);
  auto it = std::search(sequence.begin(), sequence.end(), expected.begin(), expected.end());
  EXPECT_NE(it, sequence.end()) << "walk -> sit -> stand -> walk";
}

TEST(SocialForce, ConversationGroupStandsFacingItsCentre) {
  const scenes::SceneDescription corridor = scenes::BuildScene("corridor", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec talk;
  talk.count = 4;
  talk.spawn_point = FloorPoint{0.0, 0.0};
  talk.behaviour = Behaviour::kConverse;
  spec.groups = {talk};
  SocialForceModel model(spec, corridor, 3);
  for (int frame = 0; frame < 8 * 30; ++frame) model.Step(kDt, FarRobot());
  int gesturing = 0;
  for (const AgentState& a : model.Agents()) {
    EXPECT_TRUE(a.pose == PoseState::kStand || a.pose == PoseState::kGesture);
    gesturing += a.pose == PoseState::kGesture;
    const double to_centre = std::atan2(-a.y, -a.x);
    EXPECT_LT(std::abs(std::remainder(a.yaw - to_centre, 2 * kPi)), 0.3);
    EXPECT_GT(std::hypot(a.x, a.y), 0.4);
    EXPECT_LT(std::hypot(a.x, a.y), 1.1);
  }
  EXPECT_EQ(gesturing, 1) << "one speaker at a time";
  EXPECT_GE(MinPairDistance(model.Agents()), 0.55);
}

TEST(SocialForce, WalkTogetherGroupStaysTogether) {
  const scenes::SceneDescription lobby = scenes::BuildScene("lobby", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec group = Group(4, "entrance", "corridor_end");
  group.walk_together = true;
  spec.groups = {group};
  SocialForceModel model(spec, lobby, 11);
  double max_spread = 0;
  int frames = 0;
  for (; frames < 60 * 30; ++frames) {
    model.Step(kDt, FarRobot());
    bool all = true;
    for (const AgentState& a : model.Agents()) all &= a.present;
    if (!all) break;
    double cx = 0, cy = 0;
    for (const AgentState& a : model.Agents()) {
      cx += a.x / 4;
      cy += a.y / 4;
    }
    for (const AgentState& a : model.Agents())
      max_spread = std::max(max_spread, std::hypot(a.x - cx, a.y - cy));
  }
  EXPECT_LT(frames, 60 * 30) << "the group arrived";
  EXPECT_LT(max_spread, 2.0);
  // about 20 m at a group's pace (slower than alone: the gaze force brakes the front walkers)
  EXPECT_LT(frames, 35 * 30);
}

TEST(SocialForce, SpawnTimingFollowsTheScript) {
  const scenes::SceneDescription corridor = scenes::BuildScene("corridor", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec g = Group(3, "spawn_west", "goal_east");
  g.start_time = 2.0;
  g.spawn_interval = 1.0;
  spec.groups = {g};
  SocialForceModel model(spec, corridor, 2);
  for (const AgentState& a : model.Agents()) EXPECT_FALSE(a.present);
  double entered[3] = {-1, -1, -1};
  for (int frame = 0; frame < 6 * 30; ++frame) {
    model.Step(kDt, FarRobot());
    for (int k = 0; k < 3; ++k) {
      if (model.Agents()[k].present && entered[k] < 0) entered[k] = model.Time();
    }
  }
  EXPECT_NEAR(entered[0], 2.0, kDt);
  EXPECT_NEAR(entered[1], 3.0, kDt);
  EXPECT_NEAR(entered[2], 4.0, kDt);
  EXPECT_EQ(model.Agents()[2].id, 3);
}

TEST(SocialForce, GaitPhaseFollowsDistanceWalked) {
  const scenes::SceneDescription corridor = scenes::BuildScene("corridor", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec g;
  g.spawn_point = FloorPoint{-8.0, 0.0};
  g.waypoints = {FloorPoint{8.0, 0.0}};
  g.speed = 1.34;
  spec.groups = {g};
  SocialForceModel model(spec, corridor, 4);
  double phase_total = 0, expected_total = 0;
  AgentState before = model.Agents()[0];
  for (int frame = 0; frame < 8 * 30; ++frame) {
    model.Step(kDt, FarRobot());
    const AgentState& now = model.Agents()[0];
    phase_total += std::remainder(now.gait_phase - before.gait_phase, 2 * kPi);
    expected_total +=
        2 * kPi * std::hypot(now.x - before.x, now.y - before.y) / now.gait_cycle_length;
    before = now;
  }
  EXPECT_NEAR(phase_total, expected_total, 1e-6 * expected_total);
  // at the nominal speed, the documented 1.4 m cycle
  EXPECT_NEAR(model.Agents()[0].gait_cycle_length, 1.4, 0.05);
  EXPECT_EQ(model.Agents()[0].pose, PoseState::kWalk);
  EXPECT_NEAR(model.Agents()[0].yaw, 0.0, 0.05);
}

TEST(SocialForce, FollowersKeepBehindTheRobot) {
  const scenes::SceneDescription lobby = scenes::BuildScene("lobby", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec g;
  g.count = 5;
  g.spawn_region = "lobby";
  g.behaviour = Behaviour::kFollowRobot;
  spec.groups = {g};
  SocialForceModel model(spec, lobby, 8);
  RobotFloorState robot;
  robot.x = -2.0;
  robot.y = 0.0;
  robot.vx = 0.7;
  for (int frame = 0; frame < 20 * 30; ++frame) {
    robot.x = std::min(-2.0 + 0.7 * model.Time(), 16.0);
    robot.vx = robot.x < 16.0 ? 0.7 : 0.0;
    model.Step(kDt, robot);
  }
  for (const AgentState& a : model.Agents()) {
    EXPECT_LT(a.x, robot.x - 0.5) << a.id;
    EXPECT_LT(std::hypot(a.x - robot.x, a.y - robot.y), 4.0) << a.id;
  }
}

TEST(SocialForce, BendAndPresentPoses) {
  const scenes::SceneDescription posters =
      scenes::BuildScene("poster_room", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec presenter;
  presenter.spawn_region = "presenter_0";
  presenter.behaviour = Behaviour::kPresent;
  presenter.action_duration = 3.0;
  PeopleGroupSpec viewer;
  viewer.spawn_region = "entrance";
  viewer.goal_region = "audience_0";
  viewer.behaviour = Behaviour::kBend;
  viewer.action_duration = 4.0;
  viewer.leave_at_end = false;
  spec.groups = {presenter, viewer};
  SocialForceModel model(spec, posters, 6);
  bool presenter_gestured = false, presenter_paused = false, viewer_bent = false;
  double bend_time = 0;
  for (int frame = 0; frame < 40 * 30; ++frame) {
    model.Step(kDt, FarRobot());
    presenter_gestured |= model.Agents()[0].pose == PoseState::kGesture;
    presenter_paused |= presenter_gestured && model.Agents()[0].pose == PoseState::kStand;
    if (model.Agents()[1].pose == PoseState::kBend) {
      viewer_bent = true;
      bend_time += kDt;
    }
  }
  EXPECT_TRUE(presenter_gestured);
  EXPECT_TRUE(presenter_paused);
  EXPECT_TRUE(viewer_bent);
  EXPECT_NEAR(bend_time, 4.0, 2 * kDt);
  EXPECT_EQ(model.Agents()[1].pose, PoseState::kStand);
  EXPECT_TRUE(model.Agents()[1].present);
}

TEST(SocialForce, LoopingWalkerKeepsGoing) {
  const scenes::SceneDescription office = scenes::BuildScene("office", scenes::SceneOptions{});
  CrowdSpec spec;
  PeopleGroupSpec g;
  g.spawn_region = "spawn_door";
  g.waypoints = {FloorPoint{0.0, 3.0}, FloorPoint{0.0, -0.8}, FloorPoint{5.0, -0.5}};
  g.loop = true;
  spec.groups = {g};
  SocialForceModel model(spec, office, 9);
  double max_x = -1e9, max_y = -1e9;
  for (int frame = 0; frame < 60 * 30; ++frame) {
    model.Step(kDt, FarRobot());
    max_x = std::max(max_x, model.Agents()[0].x);
    if (model.Time() > 20) max_y = std::max(max_y, model.Agents()[0].y);
  }
  EXPECT_TRUE(model.Agents()[0].present);
  EXPECT_GT(max_x, 4.3);
  EXPECT_GT(max_y, 2.4) << "back at the first waypoint after a lap";
}

TEST(SocialForce, BadScriptsNameTheField) {
  const scenes::SceneDescription corridor = scenes::BuildScene("corridor", scenes::SceneOptions{});
  CrowdSpec spec;
  spec.groups = {Group(2, "spawn_west", "goal_east"), Group(1, "nowhere", "goal_east")};
  try {
    SocialForceModel model(spec, corridor, 1);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind(
            "people[1].spawn_region: scene \"corridor\" has no region \"nowhere\"; its regions: ",
            0),
        0u)
        << e.what();
  }
  const scenes::SceneDescription posters =
      scenes::BuildScene("poster_room", scenes::SceneOptions{});
  PeopleGroupSpec sit = Group(1, "entrance", "aisle");
  sit.behaviour = Behaviour::kSit;
  spec.groups = {sit};
  try {
    MakeCrowdModel(spec, posters, 1);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "people[0].behaviour: sit needs seats, scene \"poster_room\" has none");
  }
  spec.groups = {};
  try {
    MakeCrowdModel(spec, corridor, 1);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "people: the crowd script places no agents");
  }
  PeopleGroupSpec no_spawn;
  spec.groups = {no_spawn};
  EXPECT_THROW(MakeCrowdModel(spec, corridor, 1), InputError);
}

TEST(SocialForceConfig, ValidateNamesTheField) {
  SocialForceConfig config;
  EXPECT_NO_THROW(config.Validate());
  config.relaxation_time = -1;
  try {
    config.Validate();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "social_force.relaxation_time: must be > 0, got -1");
  }
  config = SocialForceConfig{};
  config.anisotropy = 1.5;
  try {
    config.Validate();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "social_force.anisotropy: must be in [0, 1], got 1.5");
  }
  config = SocialForceConfig{};
  config.walk_speed_off = 0.3;
  try {
    config.Validate();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "social_force.walk_speed_off: must be <= walk_speed_on (0.25), got 0.3");
  }
  config = SocialForceConfig{};
  config.projection_iterations = -2;
  EXPECT_THROW(config.Validate(), InputError);
}

TEST(SocialForce, DesiredSpeedsFollowTheDistribution) {
  const scenes::SceneDescription conference =
      scenes::BuildScene("conference_floor", scenes::SceneOptions{});
  // one walker per seed on a long straight line: after a few relaxation times it walks at v0
  double sum = 0, sum2 = 0;
  const int n = 200;
  for (int k = 0; k < n; ++k) {
    CrowdSpec one;
    PeopleGroupSpec p;
    p.spawn_point = FloorPoint{-7.5, -0.5};
    p.waypoints = {FloorPoint{7.5, -0.5}};
    one.groups = {p};
    SocialForceModel walker(one, conference, 1000 + k);
    for (int frame = 0; frame < 4 * 30; ++frame) walker.Step(kDt, FarRobot());
    const double v = std::hypot(walker.Agents()[0].vx, walker.Agents()[0].vy);
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.34, 0.06);
  EXPECT_NEAR(std, 0.26, 0.06);
}

}  // namespace
}  // namespace ldt::sim
