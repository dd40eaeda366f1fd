#include "scenarios/run/overlay_video.h"

#include <cmath>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/error.h"

namespace ldt::scenarios {

void TrackColour(int id, unsigned char bgr[3]) {
  // golden-angle hue steps give neighbouring ids far-apart hues; full saturation and value
  const double hue = std::fmod(id * 137.508, 360.0) / 2.0;  // OpenCV hue in [0, 180)
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 220, 255)), out;
  cv::cvtColor(hsv, out, cv::COLOR_HSV2BGR);
  for (int k = 0; k < 3; ++k) bgr[k] = out.at<cv::Vec3b>(0, 0)[k];
}

OverlayVideo::OverlayVideo(const std::filesystem::path& base, double fps, int width, int height) {
  const cv::Size size(width, height);
  struct Choice {
    const char* codec;
    const char* ext;
  };
  for (const Choice& c : {Choice{"avc1", ".mp4"}, Choice{"mp4v", ".mp4"}, Choice{"MJPG", ".avi"}}) {
    auto writer = std::make_unique<cv::VideoWriter>();
    std::filesystem::path p = base;
    p += c.ext;
    const int fourcc = cv::VideoWriter::fourcc(c.codec[0], c.codec[1], c.codec[2], c.codec[3]);
    if (writer->open(p.string(), cv::CAP_FFMPEG, fourcc, fps, size) ||
        writer->open(p.string(), fourcc, fps, size)) {
      writer_ = std::move(writer);
      path_ = p;
      codec_ = c.codec;
      break;
    }
    std::error_code ec;
    std::filesystem::remove(p, ec);
  }
  if (!writer_)
    throw InputError(base.string() + ": cannot open a video writer (tried avc1, mp4v, MJPG)");
  if (codec_ == "MJPG")
    std::cerr << "warning: OpenCV cannot write MP4 here; the overlay video is MJPG "
              << path_.string() << "\n";
}

OverlayVideo::~OverlayVideo() {
  Close();
}

void OverlayVideo::Write(const SequenceFrame& frame, const std::vector<tracker::Track>& tracks,
                         const std::string& label) {
  cv::Mat canvas = frame.image.clone();
  // ground truth: thin white (grey for distractors)
  for (size_t k = 0; k < frame.truth.objects.size(); ++k) {
    const tracker::Box& b = frame.truth.objects[k].full_box;
    const cv::Scalar colour =
        frame.gt_class[k] == 1 ? cv::Scalar(255, 255, 255) : cv::Scalar(140, 140, 140);
    cv::rectangle(canvas, cv::Point2d(b.left, b.top),
                  cv::Point2d(b.left + b.width, b.top + b.height), colour, 1);
  }
  // tracks: a colour per id, 2 px, the id on a filled tag above the box
  for (const tracker::Track& t : tracks) {
    unsigned char c[3];
    TrackColour(t.id, c);
    const cv::Scalar colour(c[0], c[1], c[2]);
    const cv::Point top_left(static_cast<int>(std::lround(t.box.left)),
                             static_cast<int>(std::lround(t.box.top)));
    const cv::Point bottom_right(static_cast<int>(std::lround(t.box.left + t.box.width)),
                                 static_cast<int>(std::lround(t.box.top + t.box.height)));
    cv::rectangle(canvas, top_left, bottom_right, colour, 2);
    const std::string text = std::to_string(t.id);
    int baseline = 0;
    const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline);
    const cv::Point tag(top_left.x, std::max(ts.height + 2, top_left.y));
    cv::rectangle(canvas, tag + cv::Point(0, 2), tag + cv::Point(ts.width + 4, -ts.height - 2),
                  colour, cv::FILLED);
    cv::putText(canvas, text, tag + cv::Point(2, 0), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(canvas, label, cv::Point(6, canvas.rows - 8), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  writer_->write(canvas);
}

void OverlayVideo::Close() {
  if (writer_) writer_->release();
}

}  // namespace ldt::scenarios
