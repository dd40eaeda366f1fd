#pragma once
// One off-screen OpenGL context (Mesa's OSMesa, software llvmpipe) for headless rendering.
// MuJoCo renders into its own offscreen framebuffer; this context only needs to be current.
#include <memory>
#include <vector>

namespace ldt::sim {

class OsMesaContext {
 public:
  /// Creates and makes current an RGBA context with a 24-bit depth buffer of width x height px.
  /// Throws ldt::InternalError if OSMesa cannot create it.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes this context current on the calling thread again.
  void MakeCurrent();

 private:
  void* context_ = nullptr;            // OSMesaContext
  std::vector<unsigned char> buffer_;  // default framebuffer storage (RGBA)
  int width_, height_;
};

}  // namespace ldt::sim
