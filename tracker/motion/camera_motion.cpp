#include "tracker/motion/camera_motion.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "common/error.h"

namespace ldt::tracker {

bool ImageMotion::IsIdentity() const {
  return h == std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1};
}

void ImageMotion::MapPoint(double x, double y, double* out_x, double* out_y) const {
  const double w = h[6] * x + h[7] * y + h[8];
  *out_x = (h[0] * x + h[1] * y + h[2]) / w;
  *out_y = (h[3] * x + h[4] * y + h[5]) / w;
}

double ImageMotion::CentreShift(int width, int height) const {
  double x = 0.0, y = 0.0;
  MapPoint(0.5 * width, 0.5 * height, &x, &y);
  return std::hypot(x - 0.5 * width, y - 0.5 * height);
}

Box ImageMotion::Apply(const Box& box) const {
  if (IsIdentity()) return box;
  double x[4], y[4];
  MapPoint(box.left, box.top, &x[0], &y[0]);
  MapPoint(box.Right(), box.top, &x[1], &y[1]);
  MapPoint(box.left, box.Bottom(), &x[2], &y[2]);
  MapPoint(box.Right(), box.Bottom(), &x[3], &y[3]);
  return Box::FromCorners(0.5 * (x[0] + x[2]), 0.5 * (y[0] + y[1]), 0.5 * (x[1] + x[3]),
                          0.5 * (y[2] + y[3]));
}

ImageMotion ImageMotion::Blend(double share) const {
  LDT_CHECK(share >= 0.0 && share <= 1.0 && std::abs(h[8]) > 1e-12,
            "camera motion: a blend needs a share in [0, 1] and h[8] != 0");
  const std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
  ImageMotion out;
  for (int i = 0; i < 9; ++i) out.h[i] = identity[i] + share * (h[i] / h[8] - identity[i]);
  return out;
}

CameraMotionEstimator::CameraMotionEstimator(const CameraMotionOptions& options)
    : options_(options) {
  LDT_CHECK(options_.width >= 16 && options_.max_corners >= options_.min_matches &&
                options_.min_matches >= 4,
            "camera motion: width >= 16 and max_corners >= min_matches >= 4 are needed");
}

void CameraMotionEstimator::Reset() {
  previous_ = MotionFrame{};
}

MotionFrame CameraMotionEstimator::Prepare(const cv::Mat& bgr) const {
  LDT_CHECK(!bgr.empty() && bgr.depth() == CV_8U && (bgr.channels() == 1 || bgr.channels() == 3),
            "camera motion needs an 8-bit grey or BGR image");
  MotionFrame frame;
  frame.frame_width = bgr.cols;
  frame.frame_height = bgr.rows;
  cv::Mat grey;
  if (bgr.channels() == 3) {
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = bgr;  // a view: copied below, by the resize or the clone
  }
  if (grey.cols <= options_.width) {
    frame.grey = bgr.channels() == 3 ? grey : grey.clone();
    return frame;
  }
  frame.scale = static_cast<double>(grey.cols) / options_.width;
  const int height = std::max(1, static_cast<int>(std::lround(grey.rows / frame.scale)));
  cv::resize(grey, frame.grey, cv::Size(options_.width, height), 0, 0, cv::INTER_AREA);
  return frame;
}

namespace {

// 255 where corners may be taken: all but the boxes (frame px; `scale` frame px per mask px)
cv::Mat FeatureMask(cv::Size size, const std::vector<Box>& boxes, double scale) {
  cv::Mat mask(size, CV_8U, cv::Scalar(255));
  for (const Box& b : boxes) {
    const PixelRect r = CoveringPixels(b, size.width, size.height, scale);
    if (r.Width() > 0 && r.Height() > 0) mask(cv::Rect(r.x1, r.y1, r.Width(), r.Height())).setTo(0);
  }
  return mask;
}

}  // namespace

ImageMotion CameraMotionEstimator::Next(const MotionFrame& frame,
                                        const std::vector<Box>& mask_boxes) {
  LDT_CHECK(!frame.grey.empty() && frame.grey.type() == CV_8UC1,
            "camera motion: the frame is not a Prepare output");
  MotionFrame previous = std::move(previous_);
  previous_ = frame;
  ImageMotion motion;
  if (previous.grey.empty() || previous.grey.size() != frame.grey.size() ||
      previous.scale != frame.scale)
    return motion;
  const double scale = frame.scale;

  std::vector<cv::Point2f> from, to;
  cv::goodFeaturesToTrack(previous.grey, from, options_.max_corners, 0.01, options_.min_distance,
                          FeatureMask(previous.grey.size(), mask_boxes, scale), 3);
  if (static_cast<int>(from.size()) < options_.min_matches) return motion;
  std::vector<unsigned char> found;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(previous.grey, frame.grey, from, to, found, error, cv::Size(21, 21), 3);
  // forward-backward check: a corner on a straight edge or in flat noise slides along it, and
  // tracked back it does not return to where it started
  std::vector<cv::Point2f> back;
  std::vector<unsigned char> found_back;
  cv::calcOpticalFlowPyrLK(frame.grey, previous.grey, to, back, found_back, error, cv::Size(21, 21),
                           3);
  std::vector<cv::Point2f> a, b;
  for (size_t i = 0; i < from.size(); ++i) {
    if (found[i] == 0 || found_back[i] == 0) continue;
    if (std::hypot(back[i].x - from[i].x, back[i].y - from[i].y) > options_.max_round_trip)
      continue;
    a.push_back(from[i]);
    b.push_back(to[i]);
  }
  if (static_cast<int>(a.size()) < options_.min_matches) return motion;
  std::vector<unsigned char> inliers;
  cv::Mat fit = cv::findHomography(a, b, cv::RANSAC, options_.ransac_px, inliers, 2000, 0.995);
  if (fit.empty() || std::count(inliers.begin(), inliers.end(), 1) < options_.min_matches)
    return motion;

  // back to frame px: H_frame = S H S^-1 with S = diag(scale, scale, 1)
  ImageMotion estimate;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      double v = fit.at<double>(r, c);
      if (r < 2 && c == 2) v *= scale;
      if (r == 2 && c < 2) v /= scale;
      estimate.h[3 * r + c] = v;
    }
  }
  const double norm = estimate.h[8];
  if (!(std::abs(norm) > 1e-12)) return motion;
  for (double& v : estimate.h) v /= norm;

  // plausibility: the centre's displacement and the local scale
  const double shift = estimate.CentreShift(frame.frame_width, frame.frame_height);
  const double det = estimate.h[0] * estimate.h[4] - estimate.h[1] * estimate.h[3];
  if (!std::isfinite(shift) || shift > options_.max_shift * frame.frame_width ||
      !(std::abs(std::sqrt(std::abs(det)) - 1.0) <= options_.max_scale))
    return motion;
  return estimate;
}

}  // namespace ldt::tracker
