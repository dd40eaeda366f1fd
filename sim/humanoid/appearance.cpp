#include "sim/humanoid/appearance.h"

#include <algorithm>

namespace ldt::sim {
namespace {

Rgba Pick(std::mt19937_64& rng, const std::vector<Rgba>& palette) {
  std::uniform_int_distribution<size_t> pick(0, palette.size() - 1);
  return palette[pick(rng)];
}

Rgba Jitter(const Rgba& c, std::mt19937_64& rng, float amount) {
  std::uniform_real_distribution<float> d(-amount, amount);
  Rgba out = c;
  for (int i = 0; i < 3; ++i) out[i] = std::clamp(c[i] + d(rng), 0.f, 1.f);
  return out;
}

}  // namespace

const char* ClothingPatternName(ClothingPattern pattern) {
  switch (pattern) {
    case ClothingPattern::kPlain:
      return "plain";
    case ClothingPattern::kStripes:
      return "stripes";
    case ClothingPattern::kChecker:
      return "checker";
    case ClothingPattern::kSpeckle:
      return "speckle";
  }
  return "plain";
}

const char* HairStyleName(HairStyle style) {
  switch (style) {
    case HairStyle::kShort:
      return "short";
    case HairStyle::kLong:
      return "long";
    case HairStyle::kBun:
      return "bun";
    case HairStyle::kBald:
      return "bald";
  }
  return "short";
}

Appearance RandomAppearance(std::mt19937_64& rng) {
  static const std::vector<Rgba> kSkin = {{0.98f, 0.85f, 0.76f, 1}, {0.96f, 0.80f, 0.69f, 1},
                                          {0.87f, 0.67f, 0.53f, 1}, {0.78f, 0.60f, 0.44f, 1},
                                          {0.66f, 0.48f, 0.35f, 1}, {0.52f, 0.36f, 0.25f, 1},
                                          {0.36f, 0.24f, 0.16f, 1}};
  static const std::vector<Rgba> kHair = {{0.08f, 0.06f, 0.05f, 1},
                                          {0.30f, 0.20f, 0.12f, 1},
                                          {0.60f, 0.45f, 0.25f, 1},
                                          {0.55f, 0.55f, 0.55f, 1},
                                          {0.45f, 0.18f, 0.08f, 1}};
  static const std::vector<Rgba> kShirt = {{0.80f, 0.10f, 0.10f, 1}, {0.10f, 0.30f, 0.75f, 1},
                                           {0.10f, 0.55f, 0.25f, 1}, {0.90f, 0.90f, 0.90f, 1},
                                           {0.15f, 0.15f, 0.15f, 1}, {0.95f, 0.75f, 0.10f, 1},
                                           {0.50f, 0.20f, 0.60f, 1}, {0.95f, 0.50f, 0.10f, 1},
                                           {0.40f, 0.70f, 0.90f, 1}, {0.60f, 0.40f, 0.30f, 1}};
  static const std::vector<Rgba> kTrousers = {{0.10f, 0.12f, 0.25f, 1},
                                              {0.15f, 0.15f, 0.15f, 1},
                                              {0.45f, 0.40f, 0.30f, 1},
                                              {0.30f, 0.35f, 0.55f, 1},
                                              {0.55f, 0.55f, 0.55f, 1}};
  Appearance a;
  std::normal_distribution<double> height(1.72, 0.09);
  a.height_m = std::clamp(height(rng), 1.5, 1.95);
  std::uniform_real_distribution<double> build(0.85, 1.25);
  a.build = build(rng);
  a.skin = Jitter(Pick(rng, kSkin), rng, 0.03f);
  a.hair = Jitter(Pick(rng, kHair), rng, 0.03f);
  a.shirt = Jitter(Pick(rng, kShirt), rng, 0.06f);
  a.trousers = Jitter(Pick(rng, kTrousers), rng, 0.04f);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  a.backpack = u(rng) < 0.2;
  a.shoulder_bag = !a.backpack && u(rng) < 0.15;
  a.jacket = u(rng) < 0.2;
  a.accessory = Jitter(Pick(rng, kTrousers), rng, 0.05f);
  // drawn last so that the draws above keep their order
  const double pattern = u(rng);
  a.shirt_pattern = pattern < 0.55   ? ClothingPattern::kPlain
                    : pattern < 0.75 ? ClothingPattern::kStripes
                    : pattern < 0.88 ? ClothingPattern::kChecker
                                     : ClothingPattern::kSpeckle;
  a.shirt_pattern_colour = Jitter(Pick(rng, kShirt), rng, 0.05f);
  const double hair = u(rng);
  a.hair_style = hair < 0.5    ? HairStyle::kShort
                 : hair < 0.75 ? HairStyle::kLong
                 : hair < 0.9  ? HairStyle::kBun
                               : HairStyle::kBald;
  return a;
}

Appearance SimilarAppearance(const Appearance& base, std::mt19937_64& rng) {
  Appearance a = base;
  std::normal_distribution<double> dh(0.0, 0.03);
  a.height_m = std::clamp(base.height_m + dh(rng), 1.5, 1.95);
  a.shirt = Jitter(base.shirt, rng, 0.03f);
  a.trousers = Jitter(base.trousers, rng, 0.03f);
  a.shirt_pattern_colour = Jitter(base.shirt_pattern_colour, rng, 0.03f);
  return a;
}

}  // namespace ldt::sim
