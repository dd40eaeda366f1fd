#include "metrics/timeline_plot.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"

namespace ldt::metrics {

TimelineState Timeline::At(int gt, int t) const {
  const auto& e = events.at(gt);
  const auto it = std::lower_bound(
      e.begin(), e.end(), t, [](const TimelineEvent& a, int time) { return a.timestep < time; });
  return it != e.end() && it->timestep == t ? it->state : TimelineState::kAbsent;
}

Timeline BuildTimeline(const SequenceData& data, const ClearDetail& detail) {
  Timeline tl;
  tl.gt_ids = data.gt_original_ids;
  tl.num_frames = data.num_timesteps;
  tl.events.assign(data.num_gt_ids, {});
  for (int k = 0; k < data.NumStored(); ++k) {
    for (size_t i = 0; i < data.gt_ids[k].size(); ++i) {
      TimelineState s = TimelineState::kMissed;
      if (!detail.matched_tracker.empty() && detail.matched_tracker[k][i] >= 0)
        s = detail.is_switch[k][i] ? TimelineState::kSwitched : TimelineState::kTracked;
      tl.events[data.gt_ids[k][i]].push_back({data.timesteps[k], s});
    }
  }
  return tl;
}

std::vector<unsigned char> RenderTimelinePng(const Timeline& tl, const std::string& title,
                                             int max_width_px) {
  LDT_CHECK(max_width_px > 0, "max_width_px must be positive");
  const int num_frames = tl.num_frames;
  const int rows = static_cast<int>(tl.events.size());
  // short sequences get wider cells (up to 10 px a frame, about 800 px in all)
  const int columns = std::max(1, std::min(num_frames, max_width_px));
  const int cell_w =
      num_frames > 0 && num_frames <= max_width_px ? std::clamp(800 / num_frames, 1, 10) : 1;
  const int row_h = 10, label_w = 70, top = 44, bottom = 20, right = 10;
  const int plot_w = std::max(columns * cell_w, 320);
  const int width = label_w + plot_w + right, height = top + std::max(1, rows) * row_h + bottom;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));

  // colours (BGR): tracked green, switched red, missed grey, absent white
  const cv::Scalar colours[4] = {cv::Scalar(255, 255, 255), cv::Scalar(60, 170, 60),
                                 cv::Scalar(40, 40, 220), cv::Scalar(170, 170, 170)};
  const auto severity = [](TimelineState s) {
    switch (s) {
      case TimelineState::kSwitched:
        return 3;
      case TimelineState::kMissed:
        return 2;
      case TimelineState::kTracked:
        return 1;
      default:
        return 0;
    }
  };
  cv::putText(img, title, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  const char* names[4] = {"absent", "tracked", "switched", "missed"};
  int x = 4;
  for (int k = 1; k < 4; ++k) {
    cv::rectangle(img, cv::Rect(x, 22, 12, 10), colours[k], cv::FILLED);
    cv::putText(img, names[k], {x + 16, 31}, cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    x += 90;
  }
  for (int r = 0; r < rows; ++r) {
    const int y = top + r * row_h;
    cv::putText(img, "id " + std::to_string(tl.gt_ids[r]), {4, y + row_h - 2},
                cv::FONT_HERSHEY_SIMPLEX, 0.3, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    // the worst state of each pixel column: frame f falls into column
    // floor(((f + 1) * columns - 1) / num_frames), i.e. column c holds frames
    // [c * num_frames / columns, (c + 1) * num_frames / columns)
    std::vector<TimelineState> worst(columns, TimelineState::kAbsent);
    for (const TimelineEvent& e : tl.events[r]) {
      if (e.timestep < 0 || e.timestep >= num_frames) continue;
      const int c =
          static_cast<int>(((static_cast<long long>(e.timestep) + 1) * columns - 1) / num_frames);
      if (severity(e.state) > severity(worst[c])) worst[c] = e.state;
    }
    for (int c = 0; c < columns; ++c) {
      if (worst[c] != TimelineState::kAbsent)
        cv::rectangle(img, cv::Rect(label_w + c * cell_w, y + 1, cell_w, row_h - 2),
                      colours[static_cast<int>(worst[c])], cv::FILLED);
    }
  }
  cv::putText(img, "frame 1", {label_w, height - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.3,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const std::string last = "frame " + std::to_string(num_frames);
  cv::putText(img, last,
              {label_w + columns * cell_w - 6 * static_cast<int>(last.size()), height - 6},
              cv::FONT_HERSHEY_SIMPLEX, 0.3, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<unsigned char> png;
  LDT_CHECK(cv::imencode(".png", img, png), "PNG encoding failed");
  return png;
}

void WriteTimelinePng(const std::filesystem::path& path, const Timeline& timeline,
                      const std::string& title) {
  WriteFileAtomic(path, RenderTimelinePng(timeline, title));
}

}  // namespace ldt::metrics
