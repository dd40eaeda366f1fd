#pragma once
// An articulated humanoid as an MJCF body tree (pelvis, torso, head, upper and lower arms, hands,
// thighs, shins, feet), with segment lengths from the person's height (Winter's anthropometric
// ratios). Body frame: x forward, y left, z up, origin on the floor below the pelvis.
#include <string>

#include "sim/humanoid/appearance.h"

namespace ldt::sim {

/// Segment lengths and radii of one person, metres.
struct BodyDimensions {
  double hip_height, thigh, shin, ankle_height, foot_length;
  double torso, neck_to_head, head_radius;
  double shoulder_offset, hip_offset, upper_arm, forearm, hand_radius;
  double torso_radius, pelvis_radius, thigh_radius, shin_radius, arm_radius;
};

/// Dimensions for an appearance (height, build).
BodyDimensions DimensionsFor(const Appearance& appearance);

/// Joint names (after the person prefix) that the animator drives, in a fixed order.
/// The root is a free joint named "<prefix>root".
extern const char* const kHumanoidJoints[];
extern const int kHumanoidJointCount;

/// MJCF <asset> entries of one person (textures and materials of patterned clothing), named
/// "<prefix>shirt_tex" / "<prefix>shirt"; empty for plain clothes. Goes inside the world's <asset>.
std::string HumanoidAssetsMjcf(const Appearance& appearance, const std::string& prefix);

/// MJCF text of one person: a body "<prefix>root" (free joint) holding the whole tree; every geom
/// is named "<prefix><part>". Goes inside <worldbody>; patterned clothes use the materials of
/// HumanoidAssetsMjcf(appearance, prefix), which must be in the same document. `prefix` is e.g.
/// "p7_".
std::string HumanoidBodyMjcf(const Appearance& appearance, const std::string& prefix);

}  // namespace ldt::sim
