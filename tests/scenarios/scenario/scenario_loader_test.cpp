// Scenario YAML: defaults, overrides, and error messages that name file, line, key path and reason.
#include "scenarios/scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ldt::scenarios {
namespace {

const char* kMinimal = R"(name: tiny
scene: corridor
frames: 10
robot:
  motion:
    type: translation
    velocity: [0.5, 0.0]
people:
  - count: 2
    spawn_region: spawn_west
    goal_region: goal_east
)";

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScenario(yaml, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioLoader, ParsesAMinimalScenarioWithDefaults) {
  const ScenarioSpec s = ParseScenario(kMinimal, "tiny.yaml");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.frames, 10);
  EXPECT_DOUBLE_EQ(s.fps, 30.0);
  EXPECT_EQ(s.cameras.size(), 4u);  // all of the robot's
  ASSERT_EQ(s.crowd.groups.size(), 1u);
  EXPECT_EQ(s.crowd.groups[0].count, 2);
  EXPECT_EQ(s.motion.PatternName(), "translation");
  EXPECT_EQ(s.quality.offscreen_samples, 0);  // fast defaults
}

TEST(ScenarioLoader, DefaultScenarioIsEmbeddedAndValid) {
  const ScenarioSpec s = LoadDefaultScenario();
  EXPECT_FALSE(s.name.empty());
  EXPECT_FALSE(s.crowd.groups.empty());
}

TEST(ScenarioLoader, NonNumericValueNamesTheKeyPath) {
  std::string y = kMinimal;
  y.replace(y.find("[0.5, 0.0]"), 10, "fast");
  EXPECT_EQ(ErrorOf(y),
            "bad.yaml:7: robot.motion.velocity: expected a list of 2 numbers, got \"fast\"");
  EXPECT_EQ(ErrorOf(std::string(kMinimal) + "fps: fast\n"),
            "bad.yaml:12: fps: expected a number, got \"fast\"");
}

TEST(ScenarioLoader, TheIssueExampleMessage) {
  const std::string y =
      "name: x\nscene: corridor\nrobot:\n  motion:\n    type: waypoints\n    points: [[0, 0], [1, "
      "0]]\n"
      "    speed: fast\n";
  EXPECT_EQ(ErrorOf(y), "bad.yaml:7: robot.motion.speed: expected a number, got \"fast\"");
}

TEST(ScenarioLoader, UnknownKeyIsAnErrorListingKnownKeys) {
  std::string y = kMinimal;
  y.replace(y.find("spawn_region"), 12, "spwan_region");
  const std::string e = ErrorOf(y);
  EXPECT_NE(
      e.find("bad.yaml:10: people[0].spwan_region: unknown key (known keys: count, spawn_region"),
      std::string::npos)
      << e;
}

TEST(ScenarioLoader, BadValuesSayWhy) {
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "seed: -3\n").find("seed: must be >= 0"),
            std::string::npos);
  std::string y = kMinimal;
  y.replace(y.find("scene: corridor"), 15, "scene: moon");
  EXPECT_NE(ErrorOf(y).find("bad.yaml:2: scene: unknown scene \"moon\" (known: "),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(kMinimal) + "cameras: [front, top]\n")
                .find("cameras: robot has no camera \"top\" (cameras: front, left, back, right)"),
            std::string::npos)
      << ErrorOf(std::string(kMinimal) + "cameras: [front, top]\n");
  EXPECT_NE(ErrorOf("name: Bad Name\nscene: corridor\n").find("name: use lower-case letters"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("name: x\nscene: corridor\nframes: 0\n").find("frames: must be in [1, 1000000]"),
      std::string::npos);
  EXPECT_NE(ErrorOf("name: x\n  scene: [\n").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(ErrorOf("name: x\nscene: corridor\ntrain_seeds: [1, 2]\ntest_seeds: [2]\n")
                .find("test_seeds: seed 2 is also a train seed"),
            std::string::npos);
  // issue 13, case 8: groups were capped at 500 each but their total was not
  std::string crowd = "name: x\nscene: corridor\npeople:\n";
  for (int k = 0; k < 3; ++k) crowd += "  - {count: 200, spawn: [1.0, 0.0]}\n";
  EXPECT_NE(ErrorOf(crowd).find("people: at most 500 people in all, got 600 in 3 groups"),
            std::string::npos)
      << ErrorOf(crowd);
  EXPECT_NE(ErrorOf(kMinimal + std::string("cameras: [front, front]\n"))
                .find("cameras: camera \"front\" is listed twice"),
            std::string::npos);
}

// issue 13: inputs that gave an unclear message or were accepted without a word
TEST(ScenarioLoader, KeysValuesAndPeopleAreCheckedWithFileAndLine) {
  const std::string base = "name: x\nscene: corridor\n";
  EXPECT_EQ(ErrorOf("[a, b]: 1\nname: x\n"),
            "bad.yaml:1: document: a key must be a name, got a list");
  EXPECT_EQ(ErrorOf(base + "fps: 20\nfps: 30\n"), "bad.yaml:4: fps: given twice (first on line 3)");
  EXPECT_EQ(ErrorOf(base + "fps: 1e-300\n"), "bad.yaml:3: fps: must be in [1, 240] frames/s");
  EXPECT_EQ(ErrorOf(base + "duration: 1e300\n"),
            "bad.yaml:3: duration: gives 3e+301 frames at 30 frames/s; at most 1000000");
  const auto people = [&](const std::string& group) {
    return ErrorOf(base + "people:\n  - " + group + "\n");
  };
  EXPECT_EQ(people("{count: 1, spawn_region: nowhere}"),
            "bad.yaml:4: people[0].spawn_region: scene corridor has no region \"nowhere\" "
            "(regions: spawn_west, spawn_east, goal_west, goal_east, middle, alcove_north, "
            "alcove_south)");
  EXPECT_EQ(people("{count: 1, spawn_region: spawn_west, goal_region: moon}")
                .find("bad.yaml:4: people[0].goal_region: scene corridor has no region \"moon\""),
            0u);
  EXPECT_EQ(people("{count: 1, spawn: [500, 0]}"),
            "bad.yaml:4: people[0].spawn: [500, 0] is outside the walkable floor of corridor (x in "
            "[-10, 10], y in [-2.6, 2.6])");
  EXPECT_EQ(people("{count: 1, spawn: [0, 0], waypoints: []}"),
            "bad.yaml:4: people[0].waypoints: an empty list (leave the key out for none)");
  EXPECT_EQ(
      people("{count: 1, spawn: [0, 0], waypoints: [[1, 0], [0, 9]]}")
          .find("bad.yaml:4: people[0].waypoints: point 1 [0, 9] is outside the walkable floor"),
      0u);
  // a point inside a wall of the corridor
  const scenes::SceneDescription corridor = scenes::BuildScene("corridor", {});
  const auto wall = std::find_if(
      corridor.obstacles.begin(), corridor.obstacles.end(), [&](const scenes::Footprint& o) {
        return o.kind == "wall" && std::fabs(o.center_y) < corridor.bounds.max_y;
      });
  ASSERT_NE(wall, corridor.obstacles.end());
  const std::string inside = people("{count: 1, spawn: [" + std::to_string(wall->center_x) + ", " +
                                    std::to_string(wall->center_y) + "]}");
  EXPECT_NE(inside.find("is inside a wall of corridor"), std::string::npos) << inside;
  ScenarioSpec s = ParseScenario(kMinimal, "t.yaml");
  try {
    ApplyOverrides(&s, 2000000, std::nullopt, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--frames: must be in [1, 1000000], got 2000000");
  }
}

// found by tests/fuzz/scenario_fuzzer: an absent list (waypoint motion without points) threw
// YAML::InvalidNode, an internal error
TEST(ScenarioLoader, AnAbsentRequiredListIsNamed) {
  std::string y = kMinimal;
  const std::string motion = "type: translation\n    velocity: [0.5, 0.0]";
  y.replace(y.find(motion), motion.size(), "type: waypoints");
  EXPECT_EQ(ErrorOf(y), "bad.yaml:6: robot.motion.points: required list of points is missing");
}

TEST(ScenarioLoader, RobotMotionValidationNamesTheField) {
  std::string y = kMinimal;
  y.replace(y.find("type: translation\n    velocity: [0.5, 0.0]"), 41, "type: arc\n    radius: -1");
  const std::string e = ErrorOf(y);
  EXPECT_NE(e.find("robot.motion.radius"), std::string::npos) << e;
}

TEST(ScenarioLoader, RenderSizeOverrideRecomputesIntrinsics) {
  const ScenarioSpec s =
      ParseScenario(std::string(kMinimal) + "render:\n  width: 320\n  height: 240\n", "t.yaml");
  const auto& cam = s.robot.Camera("front");
  EXPECT_EQ(cam.width, 320);
  EXPECT_DOUBLE_EQ(cam.fx, 160.0);
  EXPECT_DOUBLE_EQ(cam.cy, 120.0);
}

TEST(ScenarioLoader, CommandLineOverrides) {
  ScenarioSpec s = ParseScenario(kMinimal, "t.yaml");
  ApplyOverrides(&s, 5, 42, {"front", "back"});
  EXPECT_EQ(s.frames, 5);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.cameras, (std::vector<std::string>{"front", "back"}));
  try {
    ApplyOverrides(&s, std::nullopt, std::nullopt, {"up"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--cameras: robot has no camera \"up\" (cameras: front, left, back, right)");
  }
  // issue 13, case 10: front,front scored one sequence twice
  try {
    ApplyOverrides(&s, std::nullopt, std::nullopt, {"front", "back", "front"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--cameras: camera \"front\" is listed twice");
  }
  EXPECT_EQ(CameraListProblem({"left"}, {"front", "left"}), "");
}

}  // namespace
}  // namespace ldt::scenarios
