#include "sim/render/osmesa_context.h"

#include <GL/osmesa.h>

#include "common/error.h"

namespace ldt::sim {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  LDT_CHECK(ctx != nullptr, "OSMesaCreateContextExt failed");
  context_ = ctx;
  buffer_.resize(static_cast<size_t>(width) * height * 4);
  MakeCurrent();
}

OsMesaContext::~OsMesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::MakeCurrent() {
  const bool ok = OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(),
                                    GL_UNSIGNED_BYTE, width_, height_);
  LDT_CHECK(ok, "OSMesaMakeCurrent failed");
}

}  // namespace ldt::sim
