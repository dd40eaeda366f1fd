#include "sim/render/renderer.h"

#include <algorithm>

#include "common/error.h"
#include "sim/world/mujoco_warnings.h"

namespace ldt::sim {

Renderer::Renderer(const mjModel* model, int width, int height, const RenderQuality& quality)
    : width_(width), height_(height), quality_(quality) {
  LDT_CHECK(model->vis.global.offwidth >= width && model->vis.global.offheight >= height,
            "offscreen buffer smaller than the requested image");
  gl_ = std::make_unique<OsMesaContext>(width, height);
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  // room for every geom of the model twice over (decorations), so a crowd never fills the buffer
  // ("Pre-allocated visual geom buffer is full" dropped people from the image with 500 people)
  mjv_makeScene(model, &scene_, std::max(4000, 2 * model->ngeom + 1000));
  mjr_makeContext(model, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  ThrowIfMujocoWarned("making the off-screen render context");
  LDT_CHECK(context_.currentBuffer == mjFB_OFFSCREEN, "offscreen framebuffer not available");
  rgb_buffer_.resize(static_cast<size_t>(width) * height * 3);
  depth_buffer_.resize(static_cast<size_t>(width) * height);
}

Renderer::~Renderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void Renderer::Render(const mjModel* model, mjData* data, int camera_id,
                      const std::vector<float>& light_scale, bool want_ids, CameraImages* out) {
  gl_->MakeCurrent();
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = camera_id;
  mjv_updateScene(model, data, &option_, nullptr, &camera, mjCAT_ALL, &scene_);
  ThrowIfMujocoWarned("camera " + std::to_string(camera_id) + ": building the visual scene");
  LDT_CHECK(scene_.ngeom < scene_.maxgeom,
            "visual geom buffer full (" << scene_.maxgeom << " geoms): the image would miss some");

  // lighting schedule: scale each model light (scene lights follow model light order)
  for (int i = 0; i < scene_.nlight && i < static_cast<int>(light_scale.size()); ++i) {
    for (int c = 0; c < 3; ++c) {
      scene_.lights[i].diffuse[c] *= light_scale[i];
      scene_.lights[i].ambient[c] *= light_scale[i];
      scene_.lights[i].specular[c] *= light_scale[i];
    }
  }
  const mjrRect viewport{0, 0, width_, height_};

  // colour + depth pass
  scene_.flags[mjRND_SHADOW] = quality_.shadows ? 1 : 0;
  scene_.flags[mjRND_SEGMENT] = 0;
  scene_.flags[mjRND_IDCOLOR] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_buffer_.data(), depth_buffer_.data(), viewport, &context_);
  ThrowIfMujocoWarned("camera " + std::to_string(camera_id) + ": rendering");

  // OpenGL rows are bottom-first: flip while converting RGB -> BGR
  out->bgr.create(height_, width_, CV_8UC3);
  out->depth_m.create(height_, width_, CV_32F);
  const double extent = model->stat.extent;
  const float znear = static_cast<float>(model->vis.map.znear * extent);
  const float zfar = static_cast<float>(model->vis.map.zfar * extent);
  for (int r = 0; r < height_; ++r) {
    const int src_row = height_ - 1 - r;
    const unsigned char* src = rgb_buffer_.data() + static_cast<size_t>(src_row) * width_ * 3;
    unsigned char* dst = out->bgr.ptr<unsigned char>(r);
    const float* dsrc = depth_buffer_.data() + static_cast<size_t>(src_row) * width_;
    float* ddst = out->depth_m.ptr<float>(r);
    for (int c = 0; c < width_; ++c) {
      dst[3 * c + 0] = src[3 * c + 2];
      dst[3 * c + 1] = src[3 * c + 1];
      dst[3 * c + 2] = src[3 * c + 0];
      // OpenGL depth buffer value -> metric depth along the optical axis
      const float d = dsrc[c];
      ddst[c] = d >= 1.0f ? zfar : znear / (1.0f - d * (1.0f - znear / zfar));
    }
  }
  if (!want_ids) {
    out->geom_id.release();
    return;
  }

  // id pass: unlit, each scene geom drawn with colour segid + 1
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_SEGMENT] = 1;
  scene_.flags[mjRND_IDCOLOR] = 1;
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_buffer_.data(), nullptr, viewport, &context_);
  ThrowIfMujocoWarned("camera " + std::to_string(camera_id) + ": rendering");
  scene_.flags[mjRND_SEGMENT] = 0;
  scene_.flags[mjRND_IDCOLOR] = 0;

  // scene geom index -> model geom id
  std::vector<int> scene_to_geom(scene_.ngeom, -1);
  for (int i = 0; i < scene_.ngeom; ++i) {
    const mjvGeom& g = scene_.geoms[i];
    if (g.objtype == mjOBJ_GEOM) scene_to_geom[i] = g.objid;
  }
  out->geom_id.create(height_, width_, CV_32S);
  for (int r = 0; r < height_; ++r) {
    const unsigned char* src =
        rgb_buffer_.data() + static_cast<size_t>(height_ - 1 - r) * width_ * 3;
    int* dst = out->geom_id.ptr<int>(r);
    for (int c = 0; c < width_; ++c) {
      const int segid = src[3 * c] + (src[3 * c + 1] << 8) + (src[3 * c + 2] << 16) - 1;
      dst[c] = (segid >= 0 && segid < scene_.ngeom) ? scene_to_geom[segid] : -1;
    }
  }
}

}  // namespace ldt::sim
