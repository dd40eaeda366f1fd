#pragma once
// Headless MuJoCo renderer: per fixed camera an RGB image, metric depth and a geom-id image, all
// from one OSMesa context. Images are top-row-first (OpenCV convention), 8-bit BGR.
#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include <memory>
#include <vector>

#include "sim/render/osmesa_context.h"
#include "sim/render/render_quality.h"

namespace ldt::sim {

/// One camera's render outputs at one instant.
struct CameraImages {
  cv::Mat bgr;      // CV_8UC3, height x width
  cv::Mat depth_m;  // CV_32F, metres along the camera's optical axis (0 where nothing is drawn far
                    // away)
  cv::Mat geom_id;  // CV_32S, model geom id drawn at each pixel, -1 for none (when requested)
};

class Renderer {
 public:
  /// Prepares an OSMesa context and MuJoCo render context able to draw width x height images.
  /// The model's <visual><global offwidth offheight> must be at least that big.
  Renderer(const mjModel* model, int width, int height, const RenderQuality& quality);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders fixed camera `camera_id` for the state in `data` (kinematics already computed).
  /// `light_scale[i]` multiplies model light i's diffuse and ambient colour (empty: all 1).
  /// With `want_ids`, a second, unlit pass fills geom_id.
  void Render(const mjModel* model, mjData* data, int camera_id,
              const std::vector<float>& light_scale, bool want_ids, CameraImages* out);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  RenderQuality quality_;
  std::unique_ptr<OsMesaContext> gl_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  std::vector<unsigned char> rgb_buffer_;
  std::vector<float> depth_buffer_;
};

}  // namespace ldt::sim
