#pragma once
// A scenario's light changes over time: per light role ("ceiling", "window", "lamp") a level in
// [0, 1] that scales the scene lights' diffuse and ambient colours. Levels start from a preset and
// change by steps and ramps; flicker modulates a role during an interval. Pure function of
// simulated time (seconds), so frames can be rendered in any order.
#include <string>
#include <vector>

#include "scenes/scene.h"

namespace ldt::sim {

/// Kind of a lighting event.
enum class LightingEventKind {
  kStep,     // level jumps to `level` at `time`
  kRamp,     // level goes linearly from its value at `time` to `level` at `end_time`
  kFlicker,  // during [time, end_time] the level is multiplied by 1 - depth * w(t)
};

/// One change of the lighting schedule.
struct LightingEvent {
  LightingEventKind kind = LightingEventKind::kStep;
  std::string role = "all";  // "ceiling", "window", "lamp", or "all"
  double time = 0.0;         // s, start
  double end_time = 0.0;     // s, end (ramp, flicker)
  double level = 1.0;        // target level in [0, 1] (step, ramp)
  double frequency = 8.0;    // Hz (flicker)
  double depth = 0.5;        // modulation depth in [0, 1] (flicker)
  bool square = false;       // flicker waveform: on/off square wave instead of a sine
};

/// The lighting part of a scenario: a preset for the initial levels plus events.
struct LightingScheduleSpec {
  std::string preset = "normal";  // "normal" (all roles at 1) or "dark" (poor illumination)
  std::vector<LightingEvent> events;

  /// Throws ldt::InputError naming the field ("lighting.events[2].end_time: ...") when a value is
  /// out of range, a role or preset is unknown, or two steps/ramps of one role overlap.
  void Validate() const;
};

/// Initial level of `role` under `preset` ("dark": ceiling 0.12, lamp 0.25, window 0.05).
double PresetLevel(const std::string& preset, const std::string& role);

/// The evaluated schedule. Immutable; LevelAt is a pure function of time.
class LightingSchedule {
 public:
  /// Validates `spec` (throws ldt::InputError) and sorts its events by start time.
  explicit LightingSchedule(LightingScheduleSpec spec = LightingScheduleSpec{});

  /// Level in [0, 1] of light role `role` ("ceiling", "window", "lamp") at time `t` (s). Unknown
  /// roles follow the "ceiling" role.
  double LevelAt(const std::string& role, double t) const;

  /// The overall lighting level of `scene` at time `t` for ground truth: the mean of the role
  /// levels of its lights weighted by their diffuse intensity (in [0, 1]).
  double SceneLevelAt(const scenes::SceneDescription& scene, double t) const;

  const LightingScheduleSpec& Spec() const { return spec_; }

  /// The known light roles, in order.
  static const std::vector<std::string>& Roles();

 private:
  LightingScheduleSpec spec_;  // events sorted by (time, original order)
};

}  // namespace ldt::sim
