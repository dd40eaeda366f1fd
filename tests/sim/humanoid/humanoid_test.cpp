// The humanoid animator on a compiled body: walk cycle foot contact, smooth pose transitions,
// sitting geometry, and the appearance variety (patterns as MuJoCo textures, hair styles).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include <Eigen/Core>

#include "sim/humanoid/appearance.h"
#include "sim/humanoid/humanoid_body.h"
#include "sim/humanoid/humanoid_rig.h"
#include "sim/world/mujoco_handles.h"

namespace ldt::sim {
namespace {

struct Person {
  ModelPtr model;
  DataPtr data;
  std::unique_ptr<HumanoidRig> rig;
};

Person MakePerson(const Appearance& a) {
  Person p;
  const std::string mjcf = "<mujoco><asset>" + HumanoidAssetsMjcf(a, "p1_") +
                           "</asset><worldbody>" + HumanoidBodyMjcf(a, "p1_") +
                           "</worldbody></mujoco>";
  p.model = LoadModelFromString(mjcf, "humanoid test");
  p.data = MakeData(p.model.get());
  p.rig = std::make_unique<HumanoidRig>(p.model.get(), "p1_", a);
  return p;
}

// world position of the lowest point of a foot box (its sole centre), m
Eigen::Vector3d SoleOf(const Person& p, const char* side) {
  const int g = mj_name2id(p.model.get(), mjOBJ_GEOM, (std::string("p1_foot_") + side).c_str());
  const mjtNum* x = p.data->geom_xpos + 3 * g;
  const mjtNum* R = p.data->geom_xmat + 9 * g;
  const mjtNum* size = p.model->geom_size + 3 * g;
  // box centre minus half height along the box's z axis
  return Eigen::Vector3d(x[0] - size[2] * R[2], x[1] - size[2] * R[5], x[2] - size[2] * R[8]);
}

void Pose(Person& p, const AgentState& s, double t) {
  p.rig->Apply(s, t, p.data.get());
  mj_kinematics(p.model.get(), p.data.get());
}

struct WalkCase {
  double height, speed, cycle;
};

class WalkCycleTest : public ::testing::TestWithParam<WalkCase> {};

TEST_P(WalkCycleTest, StanceFootStaysPlanted) {
  const WalkCase c = GetParam();
  Appearance a;
  a.height_m = c.height;
  Person p = MakePerson(a);
  // walk along +x at a constant speed; the gait phase advances 2 pi per cycle length walked
  AgentState s;
  s.id = 1;
  s.pose = PoseState::kWalk;
  s.previous_pose = PoseState::kWalk;
  s.gait_cycle_length = c.cycle;
  const double dt = 1.0 / 120;
  double max_drift = 0, max_height = 0, max_lift = 0;
  Eigen::Vector3d stance_start;
  int last_stance = -1;
  for (int k = 0; k < 600; ++k) {
    const double t = k * dt;
    s.x = c.speed * t;
    s.gait_phase = std::fmod(2 * M_PI * s.x / c.cycle, 2 * M_PI);
    Pose(p, s, t);
    // the left foot is in stance for phase in [0, pi), the right one for [pi, 2 pi)
    const int stance = s.gait_phase < M_PI ? 0 : 1;
    const Eigen::Vector3d sole = SoleOf(p, stance == 0 ? "l" : "r");
    const Eigen::Vector3d swing = SoleOf(p, stance == 0 ? "r" : "l");
    if (stance != last_stance) {
      stance_start = sole;
      last_stance = stance;
    }
    max_drift = std::max(max_drift, std::abs(sole.x() - stance_start.x()));
    max_height = std::max(max_height, std::abs(sole.z()));
    max_lift = std::max(max_lift, swing.z());
  }
  EXPECT_LT(max_drift, kStanceFootTolerance) << "stance foot slides";
  EXPECT_LT(max_height, 0.01) << "stance foot leaves the floor";
  EXPECT_GT(max_lift, 0.04) << "swing foot does not clear the floor";
}

INSTANTIATE_TEST_SUITE_P(SpeedsAndHeights, WalkCycleTest,
                         ::testing::Values(WalkCase{1.75, 1.34, 1.4}, WalkCase{1.55, 0.8, 1.08},
                                           WalkCase{1.92, 1.8, 1.62}, WalkCase{1.6, 1.5, 1.48}));

TEST(HumanoidPose, StandingFeetStayOnTheFloorWhileSwaying) {
  Appearance a;
  Person p = MakePerson(a);
  AgentState s;
  s.id = 3;
  s.pose = s.previous_pose = PoseState::kStand;
  Pose(p, s, 0.0);
  const Eigen::Vector3d start = SoleOf(p, "l");
  double max_drift = 0, pelvis_min = 1e9, pelvis_max = -1e9;
  for (int k = 0; k < 300; ++k) {
    Pose(p, s, k * 0.05);
    max_drift = std::max(max_drift, (SoleOf(p, "l") - start).norm());
    pelvis_min = std::min(pelvis_min, p.data->qpos[0]);
    pelvis_max = std::max(pelvis_max, p.data->qpos[0]);
  }
  EXPECT_LT(max_drift, 0.005);
  EXPECT_GT(pelvis_max - pelvis_min, 0.01) << "no idle sway";
}

TEST(HumanoidPose, SitDownAndStandUpAreSmooth) {
  Appearance a;
  Person p = MakePerson(a);
  AgentState s;
  s.id = 2;
  s.seat_height = 0.45;
  // stand -> sit for 3 s, then sit -> stand: the pelvis moves continuously, no jumps
  double last_z = -1, max_step = 0;
  const double dt = 1.0 / 30;
  for (int k = 0; k < 180; ++k) {
    const double t = k * dt;
    if (t < 3.0) {
      s.previous_pose = PoseState::kStand;
      s.pose = PoseState::kSit;
      s.pose_time = t;
    } else {
      s.previous_pose = PoseState::kSit;
      s.pose = PoseState::kStand;
      s.pose_time = t - 3.0;
    }
    Pose(p, s, t);
    const double z = p.data->qpos[2];
    if (last_z >= 0) max_step = std::max(max_step, std::abs(z - last_z));
    last_z = z;
    if (std::abs(t - 2.5) < 1e-9) {
      // seated: pelvis just above the seat, both feet on the floor
      const BodyDimensions d = DimensionsFor(a);
      EXPECT_NEAR(z, 0.45 + d.thigh_radius, 1e-6);
      EXPECT_NEAR(SoleOf(p, "l").z(), 0.0, 0.02);
      EXPECT_NEAR(SoleOf(p, "r").z(), 0.0, 0.02);
    }
  }
  EXPECT_NEAR(last_z, DimensionsFor(a).hip_height, 0.01) << "did not stand up";
  EXPECT_LT(max_step, 0.03) << "pelvis jumps between frames";
}

TEST(HumanoidPose, BendLowersTheHeadAndKeepsFeetDown) {
  Appearance a;
  Person p = MakePerson(a);
  AgentState s;
  s.id = 1;
  s.pose = s.previous_pose = PoseState::kStand;
  Pose(p, s, 0.0);
  const int head = mj_name2id(p.model.get(), mjOBJ_GEOM, "p1_head");
  const double standing = p.data->geom_xpos[3 * head + 2];
  s.previous_pose = PoseState::kStand;
  s.pose = PoseState::kBend;
  s.pose_time = 2.0;
  Pose(p, s, 2.0);
  EXPECT_LT(p.data->geom_xpos[3 * head + 2], standing - 0.25);
  EXPECT_NEAR(SoleOf(p, "l").z(), 0.0, 0.01);
}

TEST(Appearance, DrawsEveryPatternHairStyleAndAccessory) {
  std::mt19937_64 rng(5);
  std::set<std::string> patterns, hair;
  int backpacks = 0, bags = 0, jackets = 0;
  for (int i = 0; i < 300; ++i) {
    const Appearance a = RandomAppearance(rng);
    EXPECT_GE(a.height_m, 1.5);
    EXPECT_LE(a.height_m, 1.95);
    patterns.insert(ClothingPatternName(a.shirt_pattern));
    hair.insert(HairStyleName(a.hair_style));
    backpacks += a.backpack;
    bags += a.shoulder_bag;
    jackets += a.jacket;
  }
  EXPECT_EQ(patterns, (std::set<std::string>{"plain", "stripes", "checker", "speckle"}));
  EXPECT_EQ(hair, (std::set<std::string>{"short", "long", "bun", "bald"}));
  EXPECT_GT(backpacks, 20);
  EXPECT_GT(bags, 10);
  EXPECT_GT(jackets, 20);
}

TEST(Appearance, PatternedClothesCompileAsTexturedMaterials) {
  for (ClothingPattern pattern :
       {ClothingPattern::kStripes, ClothingPattern::kChecker, ClothingPattern::kSpeckle}) {
    Appearance a;
    a.shirt_pattern = pattern;
    a.jacket = true;
    a.hair_style = HairStyle::kLong;
    Person p = MakePerson(a);
    EXPECT_EQ(p.model->ntex, 1) << ClothingPatternName(pattern);
    const int torso = mj_name2id(p.model.get(), mjOBJ_GEOM, "p1_shirt_front");
    ASSERT_GE(torso, 0);
    EXPECT_EQ(p.model->geom_matid[torso], mj_name2id(p.model.get(), mjOBJ_MATERIAL, "p1_shirt"));
  }
  Appearance plain;
  EXPECT_EQ(HumanoidAssetsMjcf(plain, "p1_"), "");
}

TEST(Appearance, SimilarClothingKeepsPatternAndColours) {
  std::mt19937_64 rng(11);
  Appearance base = RandomAppearance(rng);
  base.shirt_pattern = ClothingPattern::kStripes;
  const Appearance twin = SimilarAppearance(base, rng);
  EXPECT_EQ(twin.shirt_pattern, base.shirt_pattern);
  EXPECT_EQ(twin.hair_style, base.hair_style);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(twin.shirt[i], base.shirt[i], 0.031);
}

}  // namespace
}  // namespace ldt::sim
