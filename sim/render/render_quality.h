#pragma once
// Render quality knobs (the scenario's `render:` block). Defaults are the fast settings measured
// on a 2-core llvmpipe machine; MuJoCo's own defaults are given in comments for comparison.
#include <string>

namespace ldt::sim {

struct RenderQuality {
  int offscreen_samples = 0;  // MSAA samples (MuJoCo default 4)
  int shadow_size = 1024;     // shadow map size, px (MuJoCo default 4096)
  bool shadows = false;       // every scene light casts shadows (MuJoCo default on); off: only
                              // lights the scene flags cast_shadow
  int num_slices = 12;        // tessellation of curved geoms (MuJoCo default 28)
  int num_stacks = 6;         // (MuJoCo default 16)
  int num_quads = 2;          // (MuJoCo default 4)

  /// MuJoCo's default quality (for benchmarks that compare against it).
  static RenderQuality MujocoDefaults();
  /// Throws ldt::InputError naming `path_prefix`.<field> when a value is out of range.
  void ValidateOrThrow(const std::string& path_prefix) const;
};

}  // namespace ldt::sim
