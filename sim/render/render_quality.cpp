#include "sim/render/render_quality.h"

#include "common/error.h"

namespace ldt::sim {

RenderQuality RenderQuality::MujocoDefaults() {
  RenderQuality q;
  q.offscreen_samples = 4;
  q.shadow_size = 4096;
  q.shadows = true;
  q.num_slices = 28;
  q.num_stacks = 16;
  q.num_quads = 4;
  return q;
}

void RenderQuality::ValidateOrThrow(const std::string& p) const {
  auto fail = [&](const std::string& field, const std::string& why, int value) {
    throw InputError(p + "." + field + ": " + why + ", got " + std::to_string(value));
  };
  if (offscreen_samples < 0 || offscreen_samples > 16)
    fail("offsamples", "must be in [0, 16]", offscreen_samples);
  if (shadow_size < 64 || shadow_size > 16384)
    fail("shadowsize", "must be in [64, 16384]", shadow_size);
  if (num_slices < 3 || num_slices > 64) fail("numslices", "must be in [3, 64]", num_slices);
  if (num_stacks < 2 || num_stacks > 64) fail("numstacks", "must be in [2, 64]", num_stacks);
  if (num_quads < 1 || num_quads > 16) fail("numquads", "must be in [1, 16]", num_quads);
}

}  // namespace ldt::sim
