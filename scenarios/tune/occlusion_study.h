#pragma once
// `ldtrack tune --study occlusion`: the N_reid study. A crossing scenario (walkers pass in front
// of a standing person, scenarios/suite/focus_crossing_occlusion.yaml) is re-timed so that the
// full occlusion lasts each requested number of frames (walker speed = calibrated occluding
// distance x fps / frames; the walkers start one after another), and the one-parameter grid
// (n_reid for ldtrack, track_buffer for bytetrack, max_age for sort/deepsort) is tuned on each
// variant. The occlusion length actually rendered is measured from the ground truth (the longest
// run of frames in which one person is in view at visibility < 0.1).
//   OUT/study.csv   occlusion_target,occlusion_measured,walker_speed,<param>,IDF1,IDSW,MOTA,HOTA
//   OUT/study.md    the table
//   OUT/study_IDF1.png, OUT/study_IDSW.png   metric against the parameter, one line per length
//   OUT/L<frames>/  the tune output of each variant
#include <filesystem>
#include <vector>

#include "scenarios/tune/tune_run.h"

namespace ldt::scenarios {

struct OcclusionStudyOptions {
  TuneOptions tune;                   // one scenario (the crossing), one grid axis
  std::vector<int> occlusion_frames;  // e.g. 5, 10, 20, 40, 60
};

/// Longest run of consecutive frames (in view, visibility < 0.1) of any one person in a gt.txt.
int LongestOcclusion(const std::filesystem::path& gt_file);

/// The crossing scenario re-timed: walker speed `speed_mps`, walkers one after another, frames
/// extended to cover every crossing.
ScenarioSpec RetimeCrossing(const ScenarioSpec& spec, double speed_mps);

/// Runs the study; returns the study.md text. Throws ldt::InputError for bad options.
std::string RunOcclusionStudy(const OcclusionStudyOptions& options);

}  // namespace ldt::scenarios
