#pragma once
// A contact sheet of a scenario for a person to look at: the selected cameras as columns, several
// simulated times as rows, ground-truth full boxes drawn with their person ids (distractors
// dashed and grey), one header line per row with the scenario name, time, frame and lighting.
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

#include "scenarios/scenario/scenario_spec.h"

namespace ldt::scenarios {

struct ContactSheetOptions {
  std::vector<double> times_s;  // rows; empty: `rows` times spread evenly over the scenario
  int rows = 4;
  int cell_width = 320;  // px per camera column (height keeps the camera's aspect)

  /// Throws ldt::InputError ("--times: ...") for negative or unsorted times, or rows < 1.
  void Validate(const ScenarioSpec& spec) const;
};

/// The times (s) of the sheet's rows: options.times_s, or `rows` times from 0 to the last frame.
std::vector<double> ContactSheetTimes(const ScenarioSpec& spec, const ContactSheetOptions& options);

/// Simulates the scenario and renders the sheet (CV_8UC3, BGR). Times past the scenario's end are
/// refused by Validate.
cv::Mat RenderContactSheet(const ScenarioSpec& spec, const ContactSheetOptions& options);

/// Writes `sheet` as PNG to `path` atomically. Throws ldt::InputError if `path` does not end in
/// ".png".
void WriteContactSheet(const cv::Mat& sheet, const std::filesystem::path& path);

}  // namespace ldt::scenarios
