#include "sim/ground_truth/image_appearance.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/error.h"

namespace ldt::sim {

double EstimateImageNoise(const cv::Mat& bgr, const ImageAppearanceConfig& config) {
  LDT_CHECK(bgr.type() == CV_8UC3, "image noise expects an 8-bit BGR image");
  // luma at half resolution: 2x2 means (JPEG removes most of the noise's finest scale but little
  // of the next)
  cv::Mat half(bgr.rows / 2, bgr.cols / 2, CV_32F);
  for (int r = 0; r < half.rows; ++r) {
    const uchar* a = bgr.ptr<uchar>(2 * r);
    const uchar* b = bgr.ptr<uchar>(2 * r + 1);
    float* out = half.ptr<float>(r);
    for (int c = 0; c < half.cols; ++c) {
      double sum = 0;
      for (int k = 0; k < 2; ++k) {
        const uchar* pa = a + 3 * (2 * c + k);
        const uchar* pb = b + 3 * (2 * c + k);
        sum += 0.114 * (pa[0] + pb[0]) + 0.587 * (pa[1] + pb[1]) + 0.299 * (pa[2] + pb[2]);
      }
      out[c] = static_cast<float>(0.25 * sum);
    }
  }
  if (half.cols < 3 || half.rows < 3) return 0.0;
  // robust (median) absolute Laplacian response, strided to about max_noise_samples pixels
  const long interior = static_cast<long>(half.cols - 2) * (half.rows - 2);
  const int stride =
      std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(interior) /
                                                       std::max(1, config.max_noise_samples)))));
  std::vector<float> response;
  response.reserve(static_cast<size_t>(interior / (stride * stride) + half.cols + half.rows));
  for (int r = 1; r + 1 < half.rows; r += stride) {
    const float* up = half.ptr<float>(r - 1);
    const float* mid = half.ptr<float>(r);
    const float* down = half.ptr<float>(r + 1);
    for (int c = 1; c + 1 < half.cols; c += stride) {
      const float v = up[c - 1] - 2 * up[c] + up[c + 1] - 2 * mid[c - 1] + 4 * mid[c] -
                      2 * mid[c + 1] + down[c - 1] - 2 * down[c] + down[c + 1];
      response.push_back(std::abs(v));
    }
  }
  auto median = response.begin() + static_cast<long>(response.size() / 2);
  std::nth_element(response.begin(), median, response.end());
  // white noise of sigma s: 2x2 means have sigma s / 2, their Laplacian sigma 6 s / 2
  return 2.0 * *median / (0.6745 * 6.0);
}

ImageAppearance MeasureImageAppearance(const cv::Mat& bgr, const cv::Mat& person_id, int id,
                                       const cv::Rect& box, double noise,
                                       const ImageAppearanceConfig& config) {
  LDT_CHECK(bgr.type() == CV_8UC3, "image appearance expects an 8-bit BGR image");
  LDT_CHECK(person_id.type() == CV_32S && person_id.size() == bgr.size(),
            "image appearance expects a CV_32S person-id image of the image's size");
  ImageAppearance a;
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  const cv::Rect visible = box & image;
  if (visible.area() <= 0) return a;
  const int gx = std::max(config.min_ring_px,
                          static_cast<int>(std::lround(config.ring_fraction * visible.width)));
  const int gy = std::max(config.min_ring_px,
                          static_cast<int>(std::lround(config.ring_fraction * visible.height)));
  const cv::Rect grown =
      cv::Rect(visible.x - gx, visible.y - gy, visible.width + 2 * gx, visible.height + 2 * gy) &
      image;

  // luma of the grown box
  cv::Mat y(grown.size(), CV_32F);
  for (int r = 0; r < grown.height; ++r) {
    const uchar* p = bgr.ptr<uchar>(grown.y + r) + 3 * grown.x;
    float* out = y.ptr<float>(r);
    for (int c = 0; c < grown.width; ++c, p += 3)
      out[c] = static_cast<float>(0.114 * p[0] + 0.587 * p[1] + 0.299 * p[2]);
  }

  // means: person pixels inside the visible box, ring = everything else of the grown box
  double person_sum = 0, ring_sum = 0;
  long person_n = 0, ring_n = 0;
  for (int r = 0; r < grown.height; ++r) {
    const int* ids = person_id.ptr<int>(grown.y + r) + grown.x;
    const float* row = y.ptr<float>(r);
    const bool in_rows = grown.y + r >= visible.y && grown.y + r < visible.y + visible.height;
    for (int c = 0; c < grown.width; ++c) {
      const bool in_box =
          in_rows && grown.x + c >= visible.x && grown.x + c < visible.x + visible.width;
      if (in_box && ids[c] == id) {
        person_sum += row[c];
        ++person_n;
      } else if (ids[c] != id) {
        ring_sum += row[c];
        ++ring_n;
      }
    }
  }
  if (person_n == 0) return a;
  a.measured = true;
  a.luminance = person_sum / person_n;
  a.background_luminance = ring_n > 0 ? ring_sum / ring_n : a.luminance;

  a.noise = noise;

  // contrast: RMS of (Y - background) over the person's pixels, less the noise's share
  double square_sum = 0;
  for (int r = visible.y; r < visible.y + visible.height; ++r) {
    const int* ids = person_id.ptr<int>(r);
    const float* row = y.ptr<float>(r - grown.y);
    for (int c = visible.x; c < visible.x + visible.width; ++c) {
      if (ids[c] != id) continue;
      const double d = row[c - grown.x] - a.background_luminance;
      square_sum += d * d;
    }
  }
  a.contrast = std::sqrt(std::max(0.0, square_sum / person_n - a.noise * a.noise));
  return a;
}

}  // namespace ldt::sim
