#pragma once
// Reads scenario YAML into a validated ScenarioSpec. Every error names the file, line and key
// path with the reason; nothing invalid gets through.
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario/scenario_spec.h"

namespace ldt::scenarios {

/// The most frames a scenario (frames, duration x fps) or --frames may ask for.
inline constexpr int kMaxFrames = 1000000;

/// Parses scenario text. `source_name` appears in errors; relative URDF paths resolve against
/// `base_dir`. Throws ldt::InputError.
ScenarioSpec ParseScenario(const std::string& yaml_text, const std::string& source_name,
                           const std::string& base_dir = ".");

/// Reads and parses a scenario file.
ScenarioSpec LoadScenarioFile(const std::string& path);

/// The embedded default scenario (scenarios/suite/default.yaml at build time).
ScenarioSpec LoadDefaultScenario();

/// The default scenario's YAML text.
const std::string& DefaultScenarioYaml();

/// What is wrong with a camera list for a robot with cameras `robot_cameras`: "" when each camera
/// is the robot's and none repeats; else "robot has no camera \"x\" (cameras: ...)" or "camera
/// \"x\" is listed twice" (a repeat scored one sequence twice).
std::string CameraListProblem(const std::vector<std::string>& cameras,
                              const std::vector<std::string>& robot_cameras);

/// Applies command-line overrides: frames (> 0), seed, camera subset. Throws InputError naming
/// the flag for bad values.
void ApplyOverrides(ScenarioSpec* spec, std::optional<int> frames, std::optional<uint64_t> seed,
                    const std::vector<std::string>& cameras);

}  // namespace ldt::scenarios
