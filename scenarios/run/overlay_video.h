#pragma once
// The overlay video of one sequence: each frame with the ground truth (thin white boxes;
// distractors grey) and the tracks of one tracker (a colour per id, id labels). Written with
// OpenCV's VideoWriter as MP4 (fourcc avc1, then mp4v); when neither opens, as MJPG .avi with a
// warning.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/run/frame_source.h"
#include "tracker/core/types.h"

namespace cv {
class VideoWriter;
}

namespace ldt::scenarios {

class OverlayVideo {
 public:
  /// Opens <path_without_extension>.mp4 (or .avi) for width x height frames at `fps`.
  OverlayVideo(const std::filesystem::path& path_without_extension, double fps, int width,
               int height);
  ~OverlayVideo();
  /// Draws and appends one frame.
  void Write(const SequenceFrame& frame, const std::vector<tracker::Track>& tracks,
             const std::string& label);
  /// Closes the file.
  void Close();
  /// The file written and its codec ("avc1", "mp4v" or "MJPG").
  const std::filesystem::path& path() const { return path_; }
  const std::string& codec() const { return codec_; }

 private:
  std::filesystem::path path_;
  std::string codec_;
  std::unique_ptr<cv::VideoWriter> writer_;
};

/// A distinct, stable BGR colour for track id `id` (golden-angle hue steps).
void TrackColour(int id, unsigned char bgr[3]);

}  // namespace ldt::scenarios
