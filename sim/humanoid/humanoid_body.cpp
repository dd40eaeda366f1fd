#include "sim/humanoid/humanoid_body.h"

#include <sstream>

namespace ldt::sim {

const char* const kHumanoidJoints[] = {
    "spine",           "neck",           "shoulder_l_flex", "shoulder_l_abd", "elbow_l",
    "shoulder_r_flex", "shoulder_r_abd", "elbow_r",         "hip_l",          "knee_l",
    "ankle_l",         "hip_r",          "knee_r",          "ankle_r"};
const int kHumanoidJointCount = sizeof(kHumanoidJoints) / sizeof(kHumanoidJoints[0]);

BodyDimensions DimensionsFor(const Appearance& a) {
  const double h = a.height_m, b = a.build;
  BodyDimensions d;
  d.ankle_height = 0.039 * h;
  d.shin = 0.246 * h;
  d.thigh = 0.245 * h;
  d.hip_height = d.ankle_height + d.shin + d.thigh;  // 0.53 h
  d.foot_length = 0.152 * h;
  d.torso = 0.288 * h;         // hip joint to shoulder line
  d.neck_to_head = 0.118 * h;  // shoulder line to head centre
  d.head_radius = 0.064 * h;
  d.shoulder_offset = 0.115 * h * (0.85 + 0.15 * b);
  d.hip_offset = 0.052 * h * b;
  d.upper_arm = 0.186 * h;
  d.forearm = 0.146 * h;
  d.hand_radius = 0.028 * h;
  d.torso_radius = 0.072 * h * b;
  d.pelvis_radius = 0.062 * h * b;
  d.thigh_radius = 0.036 * h * b;
  d.shin_radius = 0.026 * h * b;
  d.arm_radius = 0.022 * h * b;
  return d;
}

namespace {

std::string Rgb3(const Rgba& c) {
  std::ostringstream os;
  os << c[0] << " " << c[1] << " " << c[2];
  return os.str();
}

std::string Rgba4(const Rgba& c) {
  std::ostringstream os;
  os << c[0] << " " << c[1] << " " << c[2] << " " << c[3];
  return os.str();
}

// the colouring attribute of a shirt geom: its material when patterned, else its rgba
std::string ShirtLook(const Appearance& a, const std::string& p) {
  if (a.shirt_pattern == ClothingPattern::kPlain) return "rgba=\"" + Rgba4(a.shirt) + "\"";
  return "material=\"" + p + "shirt\"";
}

// the colouring of the torso and sleeves: the jacket's colour over the shirt
std::string UpperLook(const Appearance& a, const std::string& p) {
  return a.jacket ? "rgba=\"" + Rgba4(a.accessory) + "\"" : ShirtLook(a, p);
}

// one arm (side = +1 left, -1 right), attached at the shoulder line
void WriteArm(std::ostringstream& os, const std::string& p, const BodyDimensions& d,
              const Appearance& a, int side) {
  const char* s = side > 0 ? "l" : "r";
  os << "<body name=\"" << p << "upper_arm_" << s << "\" pos=\"0 " << side * d.shoulder_offset
     << " " << d.torso << "\">"
     << "<joint name=\"" << p << "shoulder_" << s << "_flex\" type=\"hinge\" axis=\"0 1 0\"/>"
     << "<joint name=\"" << p << "shoulder_" << s << "_abd\" type=\"hinge\" axis=\"1 0 0\"/>"
     << "<geom name=\"" << p << "upper_arm_" << s << "\" type=\"capsule\" fromto=\"0 0 0 0 0 "
     << -d.upper_arm << "\" size=\"" << d.arm_radius * (a.jacket ? 1.2 : 1.1) << "\" "
     << UpperLook(a, p) << "/>"
     << "<body name=\"" << p << "forearm_" << s << "\" pos=\"0 0 " << -d.upper_arm << "\">"
     << "<joint name=\"" << p << "elbow_" << s << "\" type=\"hinge\" axis=\"0 1 0\"/>"
     << "<geom name=\"" << p << "forearm_" << s << "\" type=\"capsule\" fromto=\"0 0 0 0 0 "
     << -d.forearm << "\" size=\"" << d.arm_radius << "\" "
     << (a.jacket ? "rgba=\"" + Rgba4(a.accessory) + "\"" : "rgba=\"" + Rgba4(a.skin) + "\"")
     << "/>"
     << "<geom name=\"" << p << "hand_" << s << "\" type=\"sphere\" pos=\"0 0 "
     << -(d.forearm + d.hand_radius) << "\" size=\"" << d.hand_radius << "\" rgba=\""
     << Rgba4(a.skin) << "\"/>"
     << "</body></body>";
}

// one leg (side = +1 left, -1 right), attached at the hip joint
void WriteLeg(std::ostringstream& os, const std::string& p, const BodyDimensions& d,
              const Appearance& a, int side) {
  const char* s = side > 0 ? "l" : "r";
  os << "<body name=\"" << p << "thigh_" << s << "\" pos=\"0 " << side * d.hip_offset << " 0\">"
     << "<joint name=\"" << p << "hip_" << s << "\" type=\"hinge\" axis=\"0 1 0\"/>"
     << "<geom name=\"" << p << "thigh_" << s << "\" type=\"capsule\" fromto=\"0 0 0 0 0 "
     << -d.thigh << "\" size=\"" << d.thigh_radius << "\" rgba=\"" << Rgba4(a.trousers) << "\"/>"
     << "<body name=\"" << p << "shin_" << s << "\" pos=\"0 0 " << -d.thigh << "\">"
     << "<joint name=\"" << p << "knee_" << s << "\" type=\"hinge\" axis=\"0 1 0\"/>"
     << "<geom name=\"" << p << "shin_" << s << "\" type=\"capsule\" fromto=\"0 0 0 0 0 " << -d.shin
     << "\" size=\"" << d.shin_radius << "\" rgba=\"" << Rgba4(a.trousers) << "\"/>"
     << "<body name=\"" << p << "foot_" << s << "\" pos=\"0 0 " << -d.shin << "\">"
     << "<joint name=\"" << p << "ankle_" << s << "\" type=\"hinge\" axis=\"0 1 0\"/>"
     << "<geom name=\"" << p << "foot_" << s << "\" type=\"box\" pos=\"" << 0.3 * d.foot_length
     << " 0 " << -0.5 * d.ankle_height << "\" size=\"" << 0.5 * d.foot_length << " "
     << 0.9 * d.shin_radius << " " << 0.5 * d.ankle_height << "\" rgba=\"" << Rgba4(a.shoes)
     << "\"/>"
     << "</body></body></body>";
}

// hair geoms of the head (head frame: origin at the neck base)
void WriteHair(std::ostringstream& os, const std::string& p, const BodyDimensions& d,
               const Appearance& a) {
  const double r = d.head_radius, zc = d.neck_to_head;
  const std::string colour = "rgba=\"" + Rgba4(a.hair) + "\"";
  if (a.hair_style == HairStyle::kBald) return;
  os << "<geom name=\"" << p << "hair\" type=\"ellipsoid\" pos=\"" << -0.15 * r << " 0 "
     << zc + 0.35 * r << "\" size=\"" << 0.95 * r << " " << 0.98 * r << " " << 0.75 * r << "\" "
     << colour << "/>";
  if (a.hair_style == HairStyle::kLong) {
    // hair falling behind the head down to the shoulders
    os << "<geom name=\"" << p << "hair_long\" type=\"ellipsoid\" pos=\"" << -0.55 * r << " 0 "
       << zc - 0.45 * r << "\" size=\"" << 0.5 * r << " " << 0.95 * r << " " << 1.25 * r << "\" "
       << colour << "/>";
  } else if (a.hair_style == HairStyle::kBun) {
    os << "<geom name=\"" << p << "hair_bun\" type=\"sphere\" pos=\"" << -1.05 * r << " 0 "
       << zc + 0.3 * r << "\" size=\"" << 0.42 * r << "\" " << colour << "/>";
  }
}

}  // namespace

std::string HumanoidAssetsMjcf(const Appearance& a, const std::string& p) {
  std::ostringstream os;
  const std::string c1 = Rgb3(a.shirt), c2 = Rgb3(a.shirt_pattern_colour);
  switch (a.shirt_pattern) {
    case ClothingPattern::kPlain:
      return "";
    case ClothingPattern::kStripes:
      // a 2-D checker stretched along the geom's local x and repeated across y: on the upright
      // torso capsule this reads as vertical stripes
      os << "<texture name=\"" << p << "shirt_tex\" type=\"2d\" builtin=\"checker\" rgb1=\"" << c1
         << "\" rgb2=\"" << c2 << "\" width=\"32\" height=\"32\"/>"
         << "<material name=\"" << p << "shirt\" texture=\"" << p
         << "shirt_tex\" texrepeat=\"0.01 14\" specular=\"0.1\" rgba=\"1 1 1 1\"/>";
      break;
    case ClothingPattern::kChecker:
      os << "<texture name=\"" << p << "shirt_tex\" type=\"2d\" builtin=\"checker\" rgb1=\"" << c1
         << "\" rgb2=\"" << c2 << "\" width=\"32\" height=\"32\"/>"
         << "<material name=\"" << p << "shirt\" texture=\"" << p
         << "shirt_tex\" texrepeat=\"10 10\" specular=\"0.1\" rgba=\"1 1 1 1\"/>";
      break;
    case ClothingPattern::kSpeckle:
      os << "<texture name=\"" << p << "shirt_tex\" type=\"2d\" builtin=\"flat\" rgb1=\"" << c1
         << "\" mark=\"random\" random=\"0.25\" markrgb=\"" << c2
         << "\" width=\"64\" height=\"64\"/>"
         << "<material name=\"" << p << "shirt\" texture=\"" << p
         << "shirt_tex\" texrepeat=\"3 3\" specular=\"0.1\" rgba=\"1 1 1 1\"/>";
      break;
  }
  return os.str();
}

std::string HumanoidBodyMjcf(const Appearance& a, const std::string& p) {
  const BodyDimensions d = DimensionsFor(a);
  std::ostringstream os;
  os << "<body name=\"" << p << "root\" pos=\"0 0 " << d.hip_height << "\">"
     << "<freejoint name=\"" << p << "root\"/>"
     << "<geom name=\"" << p << "pelvis\" type=\"capsule\" fromto=\"0 " << -d.hip_offset
     << " 0.02 0 " << d.hip_offset << " 0.02\" size=\"" << d.pelvis_radius << "\" rgba=\""
     << Rgba4(a.trousers) << "\"/>";
  // torso, head and arms hang from the spine joint
  const double jacket_scale = a.jacket ? 1.08 : 1.0;
  os << "<body name=\"" << p << "torso\" pos=\"0 0 0.04\">"
     << "<joint name=\"" << p << "spine\" type=\"hinge\" axis=\"0 1 0\"/>"
     << "<geom name=\"" << p << "torso\" type=\"capsule\" fromto=\"0 0 " << 0.9 * d.torso_radius
     << " 0 0 " << d.torso - 0.8 * d.torso_radius << "\" size=\"" << jacket_scale * d.torso_radius
     << "\" " << UpperLook(a, p) << "/>"
     << "<geom name=\"" << p << "shoulders\" type=\"capsule\" fromto=\"0 "
     << -0.8 * d.shoulder_offset << " " << d.torso - 0.6 * d.torso_radius << " 0 "
     << 0.8 * d.shoulder_offset << " " << d.torso - 0.6 * d.torso_radius << "\" size=\""
     << 0.55 * jacket_scale * d.torso_radius << "\" " << UpperLook(a, p) << "/>";
  if (a.jacket) {
    // the open jacket shows the shirt in a strip down the front
    os << "<geom name=\"" << p << "shirt_front\" type=\"box\" pos=\""
       << 0.98 * jacket_scale * d.torso_radius << " 0 " << 0.5 * d.torso << "\" size=\"0.012 "
       << 0.35 * d.torso_radius << " " << 0.36 * d.torso << "\" " << ShirtLook(a, p) << "/>";
  }
  if (a.backpack) {
    os << "<geom name=\"" << p << "backpack\" type=\"box\" pos=\"" << -(d.torso_radius + 0.06)
       << " 0 " << 0.6 * d.torso << "\" size=\"0.07 0.15 0.2\" rgba=\"" << Rgba4(a.accessory)
       << "\"/>";
  }
  if (a.shoulder_bag) {
    os << "<geom name=\"" << p << "bag\" type=\"box\" pos=\"0 " << -(d.torso_radius + 0.06) << " "
       << 0.15 * d.torso << "\" size=\"0.12 0.05 0.1\" rgba=\"" << Rgba4(a.accessory) << "\"/>"
       << "<geom name=\"" << p << "bag_strap\" type=\"capsule\" fromto=\"" << 0.9 * d.torso_radius
       << " " << -0.8 * d.torso_radius << " " << 0.2 * d.torso << " " << 0.9 * d.torso_radius << " "
       << 0.7 * d.torso_radius << " " << 0.95 * d.torso << "\" size=\"0.012\" rgba=\""
       << Rgba4(a.accessory) << "\"/>";
  }
  os << "<body name=\"" << p << "head\" pos=\"0 0 " << d.torso << "\">"
     << "<joint name=\"" << p << "neck\" type=\"hinge\" axis=\"0 1 0\"/>"
     << "<geom name=\"" << p << "neck\" type=\"capsule\" fromto=\"0 0 0 0 0 "
     << d.neck_to_head - d.head_radius << "\" size=\"" << 0.45 * d.head_radius << "\" rgba=\""
     << Rgba4(a.skin) << "\"/>"
     << "<geom name=\"" << p << "head\" type=\"sphere\" pos=\"0 0 " << d.neck_to_head
     << "\" size=\"" << d.head_radius << "\" rgba=\"" << Rgba4(a.skin) << "\"/>";
  WriteHair(os, p, d, a);
  os << "</body>";
  WriteArm(os, p, d, a, +1);
  WriteArm(os, p, d, a, -1);
  os << "</body>";
  WriteLeg(os, p, d, a, +1);
  WriteLeg(os, p, d, a, -1);
  os << "</body>";
  return os.str();
}

}  // namespace ldt::sim
