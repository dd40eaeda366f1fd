#pragma once
// How one simulated person looks: body size and colours, drawn from the scenario's seed.
#include <array>
#include <random>
#include <string>

namespace ldt::sim {

using Rgba = std::array<float, 4>;

/// Shirt (and open-jacket lining) pattern, rendered with a MuJoCo builtin texture.
enum class ClothingPattern { kPlain, kStripes, kChecker, kSpeckle };

/// Hair style: a cap of hair, long hair down to the shoulders, a bun at the back, or none.
enum class HairStyle { kShort, kLong, kBun, kBald };

/// Lower-case names ("plain", "stripes", "checker", "speckle"; "short", "long", "bun", "bald").
const char* ClothingPatternName(ClothingPattern pattern);
const char* HairStyleName(HairStyle style);

struct Appearance {
  double height_m = 1.75;  // standing height, m (1.5 .. 1.95)
  double build = 1.0;      // girth scale (0.85 slim .. 1.25 broad)
  Rgba skin{0.8f, 0.65f, 0.55f, 1.f};
  Rgba hair{0.2f, 0.15f, 0.1f, 1.f};
  Rgba shirt{0.2f, 0.3f, 0.7f, 1.f};
  ClothingPattern shirt_pattern = ClothingPattern::kPlain;
  Rgba shirt_pattern_colour{0.9f, 0.9f, 0.9f, 1.f};  // second colour of the pattern
  HairStyle hair_style = HairStyle::kShort;
  Rgba trousers{0.15f, 0.15f, 0.2f, 1.f};
  Rgba shoes{0.1f, 0.1f, 0.1f, 1.f};
  bool backpack = false;
  bool shoulder_bag = false;
  bool jacket = false;
  Rgba accessory{0.3f, 0.3f, 0.3f, 1.f};
};

/// Draws an appearance: height ~ N(1.72, 0.09) clamped to [1.5, 1.95], build, one of seven skin
/// tones, hair colour and style, shirt colour and pattern (45% patterned), trousers, accessories
/// (backpack 20%, shoulder bag, jacket 20%). Deterministic for a given generator state.
Appearance RandomAppearance(std::mt19937_64& rng);

/// A near-copy of `base` (same clothes, pattern and hair style, colour jitter <= 0.03, height
/// within a few cm): the hard case
/// for appearance-based trackers.
Appearance SimilarAppearance(const Appearance& base, std::mt19937_64& rng);

}  // namespace ldt::sim
