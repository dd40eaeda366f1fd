#pragma once
// Per-person timelines of the CLEAR matching: one row per ground-truth id, one column per frame,
// each cell absent / tracked / switched / missed; drawn as a PNG with OpenCV.
#include <filesystem>
#include <string>
#include <vector>

#include "metrics/clear_mot.h"
#include "metrics/preprocessing.h"

namespace ldt::metrics {

/// State of one gt id in one frame.
enum class TimelineState : unsigned char { kAbsent = 0, kTracked = 1, kSwitched = 2, kMissed = 3 };

/// One gt id's state at one timestep (0-based) where it is present.
struct TimelineEvent {
  int timestep = 0;
  TimelineState state = TimelineState::kAbsent;
};

/// events[gt index]: the timesteps where the id is present, increasing (memory follows the gt
/// rows, not the sequence length); gt_ids[gt index] is the id in the file (rows in increasing id
/// order).
struct Timeline {
  std::vector<long long> gt_ids;
  int num_frames = 0;  // the sequence length
  std::vector<std::vector<TimelineEvent>> events;
  /// The state of gt index `gt` at timestep `t` (kAbsent where it has no event).
  TimelineState At(int gt, int t) const;
};

/// Builds the timeline from the CLEAR matching of one sequence.
Timeline BuildTimeline(const SequenceData& data, const ClearDetail& detail);

/// Draws the timeline as PNG bytes: `title` on top, a legend, id labels on the left; at most
/// `max_width_px` frame columns (frames are merged, worst state shown: switched > missed >
/// tracked).
std::vector<unsigned char> RenderTimelinePng(const Timeline& timeline, const std::string& title,
                                             int max_width_px = 1600);

/// Renders and writes the PNG atomically to `path`.
void WriteTimelinePng(const std::filesystem::path& path, const Timeline& timeline,
                      const std::string& title);

}  // namespace ldt::metrics
