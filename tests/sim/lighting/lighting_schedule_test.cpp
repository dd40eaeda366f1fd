// Tests of the lighting schedule: values at known times for steps, ramps and flicker, presets,
// the scene-level average, and the validation messages.
#include "sim/lighting/lighting_schedule.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace ldt::sim {
namespace {

LightingEvent Step(const std::string& role, double t, double level) {
  LightingEvent e;
  e.kind = LightingEventKind::kStep;
  e.role = role;
  e.time = t;
  e.level = level;
  return e;
}

LightingEvent Ramp(const std::string& role, double t0, double t1, double level) {
  LightingEvent e = Step(role, t0, level);
  e.kind = LightingEventKind::kRamp;
  e.end_time = t1;
  return e;
}

LightingEvent Flicker(const std::string& role, double t0, double t1, double hz, double depth) {
  LightingEvent e;
  e.kind = LightingEventKind::kFlicker;
  e.role = role;
  e.time = t0;
  e.end_time = t1;
  e.frequency = hz;
  e.depth = depth;
  return e;
}

std::string ErrorOf(const LightingScheduleSpec& spec) {
  try {
    spec.Validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LightingSchedule, StepsAndRampsAtKnownTimes) {
  LightingScheduleSpec spec;
  spec.events = {Ramp("ceiling", 4.0, 6.0, 0.2), Step("ceiling", 2.0, 0.6),
                 Step("window", 1.0, 0.0)};
  const LightingSchedule schedule(spec);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("ceiling", 0.0), 1.0);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("ceiling", 1.999), 1.0);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("ceiling", 2.0), 0.6);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("ceiling", 4.0), 0.6);
  EXPECT_NEAR(schedule.LevelAt("ceiling", 5.0), 0.4, 1e-12);  // ramp midpoint
  EXPECT_DOUBLE_EQ(schedule.LevelAt("ceiling", 6.0), 0.2);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("ceiling", 100.0), 0.2);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("window", 0.5), 1.0);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("window", 1.5), 0.0);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("lamp", 5.0), 1.0);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("spotlight", 5.0), schedule.LevelAt("ceiling", 5.0));
}

TEST(LightingSchedule, AllRoleAndDarkPreset) {
  LightingScheduleSpec spec;
  spec.preset = "dark";
  spec.events = {Ramp("all", 10.0, 20.0, 1.0)};
  const LightingSchedule schedule(spec);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("ceiling", 0.0), 0.12);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("window", 0.0), 0.05);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("lamp", 0.0), 0.25);
  EXPECT_NEAR(schedule.LevelAt("ceiling", 15.0), 0.56, 1e-12);
  EXPECT_DOUBLE_EQ(schedule.LevelAt("window", 20.0), 1.0);
}

TEST(LightingSchedule, FlickerStaysWithinItsBounds) {
  LightingScheduleSpec spec;
  spec.events = {Step("ceiling", 0.0, 0.8), Flicker("ceiling", 1.0, 3.0, 5.0, 0.5)};
  const LightingSchedule schedule(spec);
  double lo = 1, hi = 0;
  for (double t = 1.0; t <= 3.0; t += 0.001) {
    const double v = schedule.LevelAt("ceiling", t);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_NEAR(lo, 0.4, 1e-3);  // 0.8 * (1 - 0.5)
  EXPECT_NEAR(hi, 0.8, 1e-9);
  EXPECT_NEAR(schedule.LevelAt("ceiling", 1.1), 0.4, 1e-9);  // half a period in: the dip
  EXPECT_DOUBLE_EQ(schedule.LevelAt("ceiling", 3.5), 0.8);   // over
  EXPECT_DOUBLE_EQ(schedule.LevelAt("window", 1.1), 1.0);    // other roles untouched

  LightingScheduleSpec square = spec;
  square.events[1].square = true;
  const LightingSchedule on_off(square);
  EXPECT_DOUBLE_EQ(on_off.LevelAt("ceiling", 1.05), 0.8);  // first half period on
  EXPECT_DOUBLE_EQ(on_off.LevelAt("ceiling", 1.15), 0.4);  // second half off
}

TEST(LightingSchedule, SceneLevelWeighsLightsByIntensity) {
  scenes::SceneDescription scene;
  scenes::SceneLight ceiling, window;
  ceiling.role = "ceiling";
  ceiling.diffuse[0] = ceiling.diffuse[1] = ceiling.diffuse[2] = 0.3;
  window.role = "window";
  window.diffuse[0] = window.diffuse[1] = window.diffuse[2] = 0.1;
  scene.lights = {ceiling, ceiling, window};
  LightingScheduleSpec spec;
  spec.events = {Step("window", 0.0, 0.0)};
  const LightingSchedule schedule(spec);
  EXPECT_NEAR(schedule.SceneLevelAt(scene, 1.0), 0.6 / 0.7, 1e-12);
  const scenes::SceneDescription hallway =
      scenes::BuildScene("dark_hallway", scenes::SceneOptions{});
  EXPECT_DOUBLE_EQ(LightingSchedule().SceneLevelAt(hallway, 0.0), 1.0);
}

TEST(LightingSchedule, ValidationNamesTheField) {
  LightingScheduleSpec spec;
  spec.preset = "dusk";
  EXPECT_EQ(ErrorOf(spec), "lighting.preset: expected \"normal\" or \"dark\", got \"dusk\"");
  spec.preset = "normal";
  spec.events = {Step("ceiling", 1.0, 0.5), Ramp("ceiling", 2.0, 2.0, 0.5)};
  EXPECT_EQ(ErrorOf(spec), "lighting.events[1].end_time: must be after time (2), got 2");
  spec.events = {Step("ceiling", 1.0, 1.5)};
  EXPECT_EQ(ErrorOf(spec), "lighting.events[0].level: must be in [0, 1], got 1.5");
  spec.events = {Step("roof", 1.0, 0.5)};
  EXPECT_EQ(ErrorOf(spec),
            "lighting.events[0].role: expected ceiling, window, lamp or all, got \"roof\"");
  spec.events = {Flicker("lamp", 1.0, 2.0, 0.0, 0.5)};
  EXPECT_EQ(ErrorOf(spec), "lighting.events[0].frequency: must be > 0 Hz, got 0");
  spec.events = {Flicker("lamp", 1.0, 2.0, 4.0, 1.2)};
  EXPECT_EQ(ErrorOf(spec), "lighting.events[0].depth: must be in [0, 1], got 1.2");
  spec.events = {Ramp("ceiling", 1.0, 5.0, 0.2), Step("all", 3.0, 0.9)};
  EXPECT_EQ(ErrorOf(spec), "lighting.events[1]: overlaps the ramp of events[0] (1 s to 5 s)");
  spec.events = {Ramp("ceiling", 1.0, 5.0, 0.2), Ramp("ceiling", 4.0, 6.0, 0.9)};
  EXPECT_EQ(ErrorOf(spec), "lighting.events[1]: overlaps the ramp of events[0] (1 s to 5 s)");
  spec.events = {Ramp("ceiling", 1.0, 5.0, 0.2), Ramp("window", 4.0, 6.0, 0.9),
                 Flicker("all", 2, 3, 4, 0.3)};
  EXPECT_EQ(ErrorOf(spec), "");
  LightingScheduleSpec dusk;
  dusk.preset = "dusk";
  EXPECT_THROW(LightingSchedule{dusk}, InputError);
}

}  // namespace
}  // namespace ldt::sim
