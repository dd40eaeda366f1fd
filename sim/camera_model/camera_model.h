#pragma once
// Camera effects applied to a rendered image, in the order a real sensor produces them: motion
// blur during the exposure, auto-exposure gain (with lag), gain noise, JPEG compression. Each
// effect has its parameters and an off switch; with all off the image passes unchanged. One
// CameraModel per camera keeps that camera's exposure state across frames; noise is seeded from
// (seed, camera, frame), so a frame's pixels do not depend on what was rendered before it except
// through the exposure state.
#include <cstdint>

#include <opencv2/core.hpp>

namespace ldt::sim {

/// Parameters of the camera effects (8-bit image units unless stated).
struct CameraModelConfig {
  struct AutoExposure {
    bool enabled = true;
    double target_mean = 110.0;  // mean grey level (0-255) the controller aims for
    double time_constant = 0.5;  // s, first-order lag of log(gain) toward its target
    double min_gain = 0.5;
    double max_gain = 8.0;
    double fixed_gain = 1.0;      // gain when disabled
    bool start_converged = true;  // the first frame starts at its target gain
  } auto_exposure;
  struct Noise {
    bool enabled = true;
    double sigma_per_gain = 1.2;  // grey levels of Gaussian noise per unit of gain (sigma = k g)
  } noise;
  struct MotionBlur {
    bool enabled = true;
    double exposure_time = 0.012;  // s
    double min_length = 1.0;       // px, shorter streaks are not applied
    double max_length = 40.0;      // px
  } motion_blur;
  struct Jpeg {
    bool enabled = true;
    int quality = 80;  // 1..100
  } jpeg;
  uint64_t seed = 0;

  /// Throws ldt::InputError naming the field ("camera_model.jpeg.quality: ...").
  void Validate() const;
};

/// Apparent image motion of the scene during a frame (px/s along image x right and y down).
struct ImageMotion {
  double vx = 0, vy = 0;
};

/// Image motion at the image centre caused by camera motion, in the camera optical frame (x right,
/// y down, z forward): angular velocity (rad/s) and linear velocity (m/s), focal lengths in px,
/// `depth` the typical scene distance (m) for the translation part.
ImageMotion ImageMotionFromCameraMotion(const double angular_velocity[3],
                                        const double linear_velocity[3], double fx, double fy,
                                        double depth);

class CameraModel {
 public:
  /// A model for camera number `camera_index` (seeds its noise). Validates `config`.
  CameraModel(const CameraModelConfig& config, int camera_index);

  /// Applies the effects to `bgr` (CV_8UC3) of frame `frame_index`; `dt` is the time since the
  /// previous frame (s), `motion` the image motion during this frame. Returns a new image.
  cv::Mat Apply(const cv::Mat& bgr, int64_t frame_index, double dt, const ImageMotion& motion);

  /// Current gain of the auto-exposure (fixed_gain when disabled).
  double Gain() const { return gain_; }
  /// Standard deviation (grey levels) of the noise added at the current gain.
  double NoiseSigma() const;
  /// Forgets the exposure state (next frame is a first frame).
  void Reset();

 private:
  CameraModelConfig config_;
  int camera_index_;
  double gain_ = 1.0;
  bool first_ = true;
};

}  // namespace ldt::sim
