// Tests of the scene library: every scene's MJCF loads in MuJoCo, names carry the "scene_"
// prefix, regions, seats and obstacles are consistent, placement is seeded.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "common/error.h"
#include "scenes/mjcf_shapes.h"
#include "scenes/scene.h"

namespace ldt::scenes {
namespace {

struct ModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

// wraps a scene in a minimal MJCF document and loads it; fails the test on a MuJoCo error
ModelPtr LoadScene(const SceneDescription& scene) {
  const std::string xml = "<mujoco model=\"t\"><asset>\n" + scene.assets_mjcf +
                          "</asset><worldbody>\n" + scene.worldbody_mjcf +
                          "</worldbody></mujoco>\n";
  const auto path =
      std::filesystem::temp_directory_path() /
      ("ldtrack_scene_test_" + scene.name + "_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << xml;
  char error[1000] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  std::filesystem::remove(path);
  EXPECT_NE(model, nullptr) << scene.name << ": " << error;
  return ModelPtr(model);
}

// distance (m) from a point to an oriented footprint rectangle, 0 inside
double DistanceToFootprint(const Footprint& f, double x, double y) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  const double lx = c * (x - f.center_x) + s * (y - f.center_y);
  const double ly = -s * (x - f.center_x) + c * (y - f.center_y);
  const double dx = std::max(std::abs(lx) - f.half_length, 0.0);
  const double dy = std::max(std::abs(ly) - f.half_width, 0.0);
  return std::hypot(dx, dy);
}

TEST(SceneLibrary, KnowsAllScenesSorted) {
  const std::vector<std::string> expected = {"conference_floor", "corridor", "dark_hallway",
                                             "furniture_room",   "lobby",    "office",
                                             "poster_room"};
  EXPECT_EQ(SceneNames(), expected);
}

TEST(SceneLibrary, UnknownSceneNamesTheKnownOnes) {
  try {
    BuildScene("garage", SceneOptions{});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown scene \"garage\"; known scenes: conference_floor, corridor, dark_hallway, "
              "furniture_room, lobby, office, poster_room");
  }
}

TEST(SceneLibrary, FindRegionNamesSceneAndRegion) {
  const SceneDescription scene = BuildScene("corridor", SceneOptions{});
  EXPECT_EQ(FindRegion(scene, "spawn_west").name, "spawn_west");
  try {
    FindRegion(scene, "roof");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(
        message.rfind("scene \"corridor\" has no region \"roof\"; its regions: spawn_west, ", 0),
        0u)
        << message;
  }
}

TEST(SceneLibrary, EverySceneLoadsInMujocoWithPrefixedNames) {
  for (const std::string& name : SceneNames()) {
    SCOPED_TRACE(name);
    const SceneDescription scene = BuildScene(name, SceneOptions{7, true});
    EXPECT_EQ(scene.name, name);
    ModelPtr model = LoadScene(scene);
    ASSERT_TRUE(model);
    EXPECT_GT(model->ngeom, 10);
    EXPECT_LE(model->ngeom, 150) << "keep llvmpipe renders cheap";
    for (int i = 0; i < model->ngeom; ++i) {
      const std::string geom = mj_id2name(model.get(), mjOBJ_GEOM, i);
      EXPECT_EQ(geom.rfind("scene_", 0), 0u) << geom;
      EXPECT_FALSE(OccluderKindFromGeomName(geom).empty()) << geom;
    }
    for (int i = 0; i < model->nmat; ++i) {
      EXPECT_EQ(std::string(mj_id2name(model.get(), mjOBJ_MATERIAL, i)).rfind("scene_", 0), 0u);
    }
    for (int i = 0; i < model->ntex; ++i) {
      EXPECT_EQ(std::string(mj_id2name(model.get(), mjOBJ_TEXTURE, i)).rfind("scene_", 0), 0u);
    }
    // no <light> in the worldbody: lights travel in SceneDescription::lights
    EXPECT_EQ(model->nlight, 0);
    EXPECT_GE(scene.lights.size(), 1u);
    EXPECT_LE(scene.lights.size(), 8u) << "MuJoCo renders at most 8 OpenGL lights (headlight off)";
    for (const SceneLight& light : scene.lights) {
      EXPECT_EQ(light.name.rfind("scene_", 0), 0u);
      EXPECT_TRUE(light.role == "ceiling" || light.role == "window" || light.role == "lamp");
    }
  }
}

TEST(SceneLibrary, RegionsLieInsideBoundsAndClearOfObstacles) {
  for (const std::string& name : SceneNames()) {
    SCOPED_TRACE(name);
    const SceneDescription scene = BuildScene(name, SceneOptions{3, true});
    ASSERT_FALSE(scene.regions.empty());
    ASSERT_FALSE(scene.obstacles.empty());
    EXPECT_LT(scene.bounds.min_x, scene.bounds.max_x);
    EXPECT_LT(scene.bounds.min_y, scene.bounds.max_y);
    for (const Region& r : scene.regions) {
      SCOPED_TRACE(r.name);
      EXPECT_LT(r.min_x, r.max_x);
      EXPECT_LT(r.min_y, r.max_y);
      EXPECT_GE(r.min_x, scene.bounds.min_x);
      EXPECT_LE(r.max_x, scene.bounds.max_x);
      EXPECT_GE(r.min_y, scene.bounds.min_y);
      EXPECT_LE(r.max_y, scene.bounds.max_y);
      // a person (radius 0.3 m) fits at the region's centre
      const double cx = 0.5 * (r.min_x + r.max_x), cy = 0.5 * (r.min_y + r.max_y);
      for (const Footprint& f : scene.obstacles) {
        EXPECT_GE(DistanceToFootprint(f, cx, cy), 0.3)
            << f.kind << " at " << f.center_x << "," << f.center_y;
      }
    }
  }
}

TEST(SceneLibrary, CorridorHasItsRegionsAndDimensions) {
  const SceneDescription scene = BuildScene("corridor", SceneOptions{});
  for (const char* region : {"spawn_west", "spawn_east", "goal_west", "goal_east"}) {
    EXPECT_NO_THROW(FindRegion(scene, region)) << region;
  }
  EXPECT_DOUBLE_EQ(scene.bounds.max_x - scene.bounds.min_x, 20.0);
  EXPECT_EQ(scene.lights.size(), 8u);  // every 3 m along 20 m, plus the fill light
  const SceneDescription dark = BuildScene("dark_hallway", SceneOptions{});
  ASSERT_FALSE(dark.lights.empty());
  EXPECT_LT(dark.lights.size(), scene.lights.size());
  EXPECT_LT(dark.lights[0].diffuse[0], 0.5 * scene.lights[0].diffuse[0]);
}

TEST(SceneLibrary, SeatsBelongToTheirChairs) {
  for (const char* name : {"furniture_room", "conference_floor", "office", "lobby"}) {
    SCOPED_TRACE(name);
    const SceneDescription scene = BuildScene(name, SceneOptions{11, true});
    ASSERT_GE(scene.seats.size(), 4u);
    for (const Seat& seat : scene.seats) {
      ASSERT_GE(seat.obstacle_index, 0);
      ASSERT_LT(seat.obstacle_index, static_cast<int>(scene.obstacles.size()));
      const Footprint& chair = scene.obstacles[seat.obstacle_index];
      EXPECT_TRUE(chair.kind == "chair" || chair.kind == "bench") << chair.kind;
      EXPECT_DOUBLE_EQ(DistanceToFootprint(chair, seat.x, seat.y), 0.0);
      EXPECT_GT(seat.height, 0.3);
      EXPECT_LT(seat.height, 0.6);
    }
  }
}

TEST(SceneLibrary, FurnitureOccludesAtPersonHeights) {
  const SceneDescription scene = BuildScene("furniture_room", SceneOptions{});
  int tables = 0, chairs = 0, boards = 0, shelves = 0;
  for (const Footprint& f : scene.obstacles) {
    tables += f.kind == "table";
    chairs += f.kind == "chair";
    boards += f.kind == "board" && f.height >= 1.8;
    shelves += f.kind == "shelf" && f.height >= 1.4;
  }
  EXPECT_EQ(tables, 2);
  EXPECT_EQ(chairs, 8);
  EXPECT_EQ(boards, 1);
  EXPECT_EQ(shelves, 2);
  EXPECT_NE(scene.worldbody_mjcf.find("name=\"scene_table_1_top\""), std::string::npos);
}

TEST(SceneLibrary, PlacementFollowsTheSeed) {
  for (const std::string& name : SceneNames()) {
    SCOPED_TRACE(name);
    const SceneDescription a = BuildScene(name, SceneOptions{5, true});
    const SceneDescription b = BuildScene(name, SceneOptions{5, true});
    EXPECT_EQ(a.assets_mjcf, b.assets_mjcf);
    EXPECT_EQ(a.worldbody_mjcf, b.worldbody_mjcf);
  }
  // posters and chairs move with the seed
  for (const char* name : {"poster_room", "furniture_room", "conference_floor", "office"}) {
    const SceneDescription a = BuildScene(name, SceneOptions{5, true});
    const SceneDescription c = BuildScene(name, SceneOptions{6, true});
    EXPECT_NE(a.assets_mjcf + a.worldbody_mjcf, c.assets_mjcf + c.worldbody_mjcf) << name;
  }
}

TEST(SceneLibrary, PosterRoomHasPresenterSpots) {
  const SceneDescription scene = BuildScene("poster_room", SceneOptions{});
  for (int k = 0; k < 12; ++k) {
    EXPECT_NO_THROW(FindRegion(scene, "presenter_" + std::to_string(k)));
    EXPECT_NO_THROW(FindRegion(scene, "audience_" + std::to_string(k)));
  }
  EXPECT_NO_THROW(FindRegion(scene, "entrance"));
}

TEST(SceneLibrary, LobbyJoinsACorridor) {
  const SceneDescription scene = BuildScene("lobby", SceneOptions{});
  for (const char* region : {"entrance", "lobby", "corridor_mouth", "corridor_end", "outside"}) {
    EXPECT_NO_THROW(FindRegion(scene, region)) << region;
  }
  EXPECT_GT(FindRegion(scene, "corridor_end").min_x, 15.0);
}

TEST(SceneLibrary, CeilingCanBeLeftOut) {
  const SceneDescription with = BuildScene("office", SceneOptions{0, true});
  const SceneDescription without = BuildScene("office", SceneOptions{0, false});
  EXPECT_NE(with.worldbody_mjcf.find("scene_ceiling_"), std::string::npos);
  EXPECT_EQ(without.worldbody_mjcf.find("scene_ceiling_"), std::string::npos);
  EXPECT_EQ(without.worldbody_mjcf.find("scene_lamp_"), std::string::npos);
  EXPECT_EQ(with.lights.size(), without.lights.size());
}

TEST(MjcfShapes, FormatsNumbersAndNames) {
  EXPECT_EQ(MjcfNumber(1.5), "1.5");
  EXPECT_EQ(MjcfNumber(-0.000001), "0");
  EXPECT_EQ(MjcfNumber(2.0), "2");
  EXPECT_EQ(MjcfNumber(0.123456), "0.12346");
  EXPECT_EQ(OccluderKindFromGeomName("scene_table_3_leg0"), "table");
  EXPECT_EQ(OccluderKindFromGeomName("scene_wall_12"), "wall");
  EXPECT_EQ(OccluderKindFromGeomName("p3_torso"), "");
  EXPECT_EQ(BoxGeomXml("scene_box_0", 1, 2, 0.5, 0.1, 0.2, 0.5, 0.0, "m"),
            "<geom name=\"scene_box_0\" type=\"box\" pos=\"1 2 0.5\" size=\"0.1 0.2 0.5\" "
            "material=\"m\" contype=\"0\" conaffinity=\"0\"/>\n");
}

}  // namespace
}  // namespace ldt::scenes
