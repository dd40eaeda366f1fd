#include "sim/lighting/lighting_schedule.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "common/math_constants.h"

namespace ldt::sim {
namespace {

std::string EventField(size_t index, const char* field) {
  return "lighting.events[" + std::to_string(index) + "]." + field;
}

bool Affects(const LightingEvent& e, const std::string& role) {
  return e.role == "all" || e.role == role;
}

std::string Number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

const std::vector<std::string>& LightingSchedule::Roles() {
  static const std::vector<std::string> roles = {"ceiling", "window", "lamp"};
  return roles;
}

double PresetLevel(const std::string& preset, const std::string& role) {
  if (preset == "dark") {
    if (role == "window") return 0.05;
    if (role == "lamp") return 0.25;
    return 0.12;
  }
  return 1.0;
}

void LightingScheduleSpec::Validate() const {
  if (preset != "normal" && preset != "dark") {
    throw InputError("lighting.preset: expected \"normal\" or \"dark\", got \"" + preset + "\"");
  }
  const auto& roles = LightingSchedule::Roles();
  for (size_t i = 0; i < events.size(); ++i) {
    const LightingEvent& e = events[i];
    if (e.role != "all" && std::find(roles.begin(), roles.end(), e.role) == roles.end()) {
      throw InputError(EventField(i, "role") + ": expected ceiling, window, lamp or all, got \"" +
                       e.role + "\"");
    }
    if (!(e.time >= 0) || !std::isfinite(e.time)) {
      throw InputError(EventField(i, "time") + ": must be a finite time >= 0, got " +
                       Number(e.time));
    }
    if (e.kind != LightingEventKind::kStep && !(e.end_time > e.time)) {
      throw InputError(EventField(i, "end_time") + ": must be after time (" + Number(e.time) +
                       "), got " + Number(e.end_time));
    }
    if (e.kind != LightingEventKind::kFlicker && !(e.level >= 0 && e.level <= 1)) {
      throw InputError(EventField(i, "level") + ": must be in [0, 1], got " + Number(e.level));
    }
    if (e.kind == LightingEventKind::kFlicker) {
      if (!(e.frequency > 0)) {
        throw InputError(EventField(i, "frequency") + ": must be > 0 Hz, got " +
                         Number(e.frequency));
      }
      if (!(e.depth >= 0 && e.depth <= 1)) {
        throw InputError(EventField(i, "depth") + ": must be in [0, 1], got " + Number(e.depth));
      }
    }
  }
  // steps and ramps of one role happen one after another: no step inside a ramp, no two ramps
  // overlapping (flicker may overlap anything)
  for (size_t i = 0; i < events.size(); ++i) {
    const LightingEvent& a = events[i];
    if (a.kind != LightingEventKind::kRamp) continue;
    for (size_t j = 0; j < events.size(); ++j) {
      const LightingEvent& b = events[j];
      if (i == j || b.kind == LightingEventKind::kFlicker) continue;
      const bool shared_role = a.role == "all" || b.role == "all" || a.role == b.role;
      if (!shared_role) continue;
      const double b_end = b.kind == LightingEventKind::kRamp ? b.end_time : b.time;
      const bool overlap = b.time < a.end_time && b_end > a.time;
      const bool step_inside =
          b.kind == LightingEventKind::kStep && b.time > a.time && b.time < a.end_time;
      if ((b.kind == LightingEventKind::kRamp && overlap && j > i) || step_inside) {
        throw InputError("lighting.events[" + std::to_string(j) +
                         "]: overlaps the ramp of events[" + std::to_string(i) + "] (" +
                         Number(a.time) + " s to " + Number(a.end_time) + " s)");
      }
    }
  }
}

LightingSchedule::LightingSchedule(LightingScheduleSpec spec) : spec_(std::move(spec)) {
  spec_.Validate();
  std::stable_sort(spec_.events.begin(), spec_.events.end(),
                   [](const LightingEvent& a, const LightingEvent& b) { return a.time < b.time; });
}

double LightingSchedule::LevelAt(const std::string& role_name, double t) const {
  const auto& roles = Roles();
  const std::string role = std::find(roles.begin(), roles.end(), role_name) == roles.end()
                               ? std::string("ceiling")
                               : role_name;
  // base level: steps and ramps in time order
  double level = PresetLevel(spec_.preset, role);
  for (const LightingEvent& e : spec_.events) {
    if (!Affects(e, role) || e.kind == LightingEventKind::kFlicker || e.time > t) continue;
    if (e.kind == LightingEventKind::kStep || t >= e.end_time) {
      level = e.level;
    } else {
      level += (e.level - level) * (t - e.time) / (e.end_time - e.time);
    }
  }
  // flicker multiplies the base level while it lasts
  for (const LightingEvent& e : spec_.events) {
    if (!Affects(e, role) || e.kind != LightingEventKind::kFlicker || t < e.time || t > e.end_time)
      continue;
    const double s = std::sin(2 * kPi * e.frequency * (t - e.time));
    const double w =
        e.square ? (s < 0 ? 1.0 : 0.0) : 0.5 * (1 - std::cos(2 * kPi * e.frequency * (t - e.time)));
    level *= 1 - e.depth * w;
  }
  return std::clamp(level, 0.0, 1.0);
}

double LightingSchedule::SceneLevelAt(const scenes::SceneDescription& scene, double t) const {
  double weighted = 0, total = 0;
  for (const scenes::SceneLight& light : scene.lights) {
    const double weight = (light.diffuse[0] + light.diffuse[1] + light.diffuse[2]) / 3;
    weighted += weight * LevelAt(light.role, t);
    total += weight;
  }
  return total > 0 ? weighted / total : LevelAt("ceiling", t);
}

}  // namespace ldt::sim
