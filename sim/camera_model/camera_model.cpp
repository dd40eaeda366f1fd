#include "sim/camera_model/camera_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace ldt::sim {
namespace {

void Require(bool ok, const std::string& field, const std::string& rule, double value) {
  if (ok) return;
  std::ostringstream os;
  os << "camera_model." << field << ": " << rule << ", got " << value;
  throw InputError(os.str());
}

// a normalized line kernel of `length` px along (dx, dy)
cv::Mat LineKernel(double length, double dx, double dy) {
  const int size = 2 * static_cast<int>(std::ceil(length / 2)) + 1;
  cv::Mat kernel = cv::Mat::zeros(size, size, CV_32F);
  const double c = (size - 1) / 2.0;
  const int samples = std::max(2, static_cast<int>(std::ceil(length * 4)));
  for (int k = 0; k < samples; ++k) {
    const double t = (static_cast<double>(k) / (samples - 1) - 0.5) * length;
    const double x = c + t * dx, y = c + t * dy;
    // bilinear splat keeps sub-pixel lengths smooth
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        const int xi = std::clamp(x0 + i, 0, size - 1), yj = std::clamp(y0 + j, 0, size - 1);
        kernel.at<float>(yj, xi) += static_cast<float>((i ? fx : 1 - fx) * (j ? fy : 1 - fy));
      }
    }
  }
  kernel /= cv::sum(kernel)[0];
  return kernel;
}

}  // namespace

void CameraModelConfig::Validate() const {
  const AutoExposure& ae = auto_exposure;
  Require(ae.target_mean > 0 && ae.target_mean < 255, "auto_exposure.target_mean",
          "must be in (0, 255)", ae.target_mean);
  Require(ae.time_constant > 0, "auto_exposure.time_constant", "must be > 0 s", ae.time_constant);
  Require(ae.min_gain > 0, "auto_exposure.min_gain", "must be > 0", ae.min_gain);
  Require(ae.max_gain >= ae.min_gain, "auto_exposure.max_gain", "must be >= min_gain", ae.max_gain);
  Require(ae.fixed_gain > 0, "auto_exposure.fixed_gain", "must be > 0", ae.fixed_gain);
  Require(noise.sigma_per_gain >= 0, "noise.sigma_per_gain", "must be >= 0", noise.sigma_per_gain);
  Require(motion_blur.exposure_time > 0, "motion_blur.exposure_time", "must be > 0 s",
          motion_blur.exposure_time);
  Require(motion_blur.min_length >= 0, "motion_blur.min_length", "must be >= 0 px",
          motion_blur.min_length);
  Require(motion_blur.max_length >= motion_blur.min_length, "motion_blur.max_length",
          "must be >= min_length", motion_blur.max_length);
  Require(jpeg.quality >= 1 && jpeg.quality <= 100, "jpeg.quality", "must be in [1, 100]",
          jpeg.quality);
}

ImageMotion ImageMotionFromCameraMotion(const double w[3], const double v[3], double fx, double fy,
                                        double depth) {
  // the pinhole motion field at the principal point: du/dt = -fx (v_x / Z + w_y),
  // dv/dt = fy (w_x - v_y / Z)
  ImageMotion m;
  const double inv_z = depth > 0 ? 1.0 / depth : 0.0;
  m.vx = fx * (-v[0] * inv_z - w[1]);
  m.vy = fy * (-v[1] * inv_z + w[0]);
  return m;
}

CameraModel::CameraModel(const CameraModelConfig& config, int camera_index)
    : config_(config), camera_index_(camera_index) {
  config_.Validate();
  Reset();
}

void CameraModel::Reset() {
  first_ = true;
  gain_ = config_.auto_exposure.enabled ? 1.0 : config_.auto_exposure.fixed_gain;
}

double CameraModel::NoiseSigma() const {
  return config_.noise.enabled ? config_.noise.sigma_per_gain * gain_ : 0.0;
}

cv::Mat CameraModel::Apply(const cv::Mat& bgr, int64_t frame_index, double dt,
                           const ImageMotion& motion) {
  LDT_CHECK(bgr.type() == CV_8UC3, "camera model expects an 8-bit BGR image");
  cv::Mat image = bgr.clone();

  // motion blur: the scene moves (vx, vy) px/s during the exposure
  if (config_.motion_blur.enabled) {
    const double speed = std::hypot(motion.vx, motion.vy);
    const double length =
        std::min(speed * config_.motion_blur.exposure_time, config_.motion_blur.max_length);
    if (length >= config_.motion_blur.min_length && length > 0) {
      cv::filter2D(image, image, -1, LineKernel(length, motion.vx / speed, motion.vy / speed),
                   cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    }
  }

  // auto-exposure: log(gain) follows log(target / mean) with a first-order lag
  if (config_.auto_exposure.enabled) {
    const auto& ae = config_.auto_exposure;
    const cv::Scalar mean = cv::mean(image);
    const double brightness = std::max(1.0, (mean[0] + mean[1] + mean[2]) / 3);
    const double target = std::clamp(ae.target_mean / brightness, ae.min_gain, ae.max_gain);
    if (first_ && ae.start_converged) {
      gain_ = target;
    } else {
      const double alpha = 1 - std::exp(-std::max(dt, 0.0) / ae.time_constant);
      gain_ = std::exp(std::log(gain_) + alpha * (std::log(target) - std::log(gain_)));
    }
  }
  first_ = false;

  // gain and noise in floating point, one rounding at the end
  const double sigma = NoiseSigma();
  if (gain_ != 1.0 || sigma > 0) {
    cv::Mat value;
    image.convertTo(value, CV_32FC3, gain_);
    if (sigma > 0) {
      const uint64_t key = config_.seed * 0x9E3779B97F4A7C15ULL +
                           static_cast<uint64_t>(camera_index_) * 0xBF58476D1CE4E5B9ULL +
                           static_cast<uint64_t>(frame_index) * 0x94D049BB133111EBULL;
      cv::RNG rng(key ^ (key >> 31));
      cv::Mat noise(value.size(), CV_32FC3);
      rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sigma));
      value += noise;
    }
    value.convertTo(image, CV_8UC3);  // saturating, rounds to nearest
  }

  // JPEG artefacts: encode and decode at the configured quality
  if (config_.jpeg.enabled) {
    std::vector<uchar> buffer;
    cv::imencode(".jpg", image, buffer, {cv::IMWRITE_JPEG_QUALITY, config_.jpeg.quality});
    image = cv::imdecode(buffer, cv::IMREAD_COLOR);
  }
  return image;
}

}  // namespace ldt::sim
