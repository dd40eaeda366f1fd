#pragma once
// `ldtrack generate`: renders a scenario and writes one MOTChallenge sequence per camera to
// OUT/<scenario>-<camera>/, resumably (see sim/dataset/mot_sequence_writer.h).
#include <filesystem>
#include <string>

#include "scenarios/scenario/scenario_spec.h"

namespace ldt::scenarios {

/// What to do with a non-empty output folder.
enum class ExistingOutput { kRefuse, kResume, kForce };

struct GenerateOptions {
  std::filesystem::path out;
  ExistingOutput existing = ExistingOutput::kRefuse;
  bool progress = true;
  /// Render at most this many new frames, then stop as an interrupted run would (0: no limit).
  /// The run stays resumable; used to test --resume and to generate in slices.
  int stop_after_frames = 0;
};

struct GenerateSummary {
  int frames_rendered = 0;  // frames rendered by this call (resumed frames excluded)
  int frames_resumed = 0;   // frames kept from an interrupted run
  int cameras = 0;
  double seconds = 0;                  // wall time of the render loop
  std::vector<std::string> sequences;  // sequence folder names
  double CameraFramesPerSecond() const {
    return seconds > 0 ? frames_rendered * cameras / seconds : 0.0;
  }
};

/// Sequence folder name of a scenario camera: "<scenario>-<camera>".
std::string SequenceName(const ScenarioSpec& spec, const std::string& camera);

/// Generates the dataset. Throws ldt::InputError when OUT is non-empty without resume/force, when a
/// resume does not match the scenario that started the run, or on write failures.
GenerateSummary GenerateDataset(const ScenarioSpec& spec, const GenerateOptions& options);

}  // namespace ldt::scenarios
