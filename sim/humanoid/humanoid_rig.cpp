#include "sim/humanoid/humanoid_rig.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ldt::sim {
namespace {

enum J {
  kSpine,
  kNeck,
  kShLFlex,
  kShLAbd,
  kElbowL,
  kShRFlex,
  kShRAbd,
  kElbowR,
  kHipL,
  kKneeL,
  kAnkleL,
  kHipR,
  kKneeR,
  kAnkleR
};

double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// hip and knee angles that put the ankle at (ax, az) relative to the hip (x forward, z up, m),
// by two-link inverse kinematics (knee bending backward), and the ankle angle keeping the foot
// flat. Targets out of reach are pulled in to 99.9% of the leg length.
void LegIk(const BodyDimensions& d, double ax, double az, double* hip, double* knee,
           double* ankle) {
  const double t = d.thigh, s = d.shin;
  const double reach = std::hypot(ax, az);
  const double dist = std::clamp(reach, std::abs(t - s) + 1e-3, 0.999 * (t + s));
  const double cos_knee = std::clamp((dist * dist - t * t - s * s) / (2 * t * s), -1.0, 1.0);
  *knee = std::acos(cos_knee);
  // a segment at absolute angle a about +y points along (-sin a, -cos a) in (x, z)
  const double to_ankle = std::atan2(-ax, -az);
  const double offset = std::atan2(s * std::sin(*knee), t + s * std::cos(*knee));
  *hip = to_ankle - offset;
  *ankle = -(*hip + *knee);
}

JointPose StandPose(const BodyDimensions& d, double t) {
  JointPose p;
  p.pelvis_height = d.hip_height;
  // idle sway: the pelvis drifts slowly fore and aft over planted feet, a little torso and head
  // motion, breathing arms
  p.pelvis_forward = 0.012 * std::sin(0.6 * t);
  p.pelvis_height = d.hip_height - 0.002;
  for (int side = 0; side < 2; ++side) {
    const int h = side ? kHipR : kHipL, k = side ? kKneeR : kKneeL, a = side ? kAnkleR : kAnkleL;
    LegIk(d, -p.pelvis_forward, d.ankle_height - p.pelvis_height, &p.angles[h], &p.angles[k],
          &p.angles[a]);
  }
  p.angles[kSpine] = 0.02 * std::sin(0.7 * t);
  p.angles[kNeck] = 0.03 * std::sin(0.45 * t + 1.0);
  p.angles[kShLAbd] = 0.08 + 0.015 * std::sin(1.1 * t);
  p.angles[kShRAbd] = -0.08 - 0.015 * std::sin(1.1 * t);
  p.angles[kElbowL] = p.angles[kElbowR] = -0.1;
  return p;
}

// body-frame ankle position of a leg at its own phase u in [0, 2 pi): stance for u in [0, pi)
// (the foot moves backward at the body's speed), swing for [pi, 2 pi) (the foot's world speed
// rises from 0 and falls back to 0, lifted by `clearance`)
void FootTarget(double u, double cycle, double clearance, double* x, double* lift) {
  const double half = 0.25 * cycle;
  if (u < M_PI) {
    *x = half - 0.5 * cycle * (u / M_PI);
    *lift = 0;
  } else {
    const double w = (u - M_PI) / M_PI;
    *x = -half + 0.5 * cycle * w - cycle * std::sin(2 * M_PI * w) / (2 * M_PI);
    *lift = clearance * std::sin(M_PI * w) * std::sin(M_PI * w);
  }
}

JointPose WalkPose(const BodyDimensions& d, double phase, double cycle_length) {
  JointPose p;
  const double leg = d.thigh + d.shin;
  const double reach = 0.97 * leg;
  // a stride too long for this body is shortened (the feet then slide a little)
  const double cycle = std::min(cycle_length, 4 * 0.5 * reach);
  const double half = 0.25 * cycle;
  const double u_l = std::fmod(std::fmod(phase, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
  const double u_r = std::fmod(u_l + M_PI, 2 * M_PI);
  double xl, ll, xr, lr;
  const double clearance = 0.06 + 0.03 * std::clamp(cycle / 1.4, 0.5, 1.5);
  FootTarget(u_l, cycle, clearance, &xl, &ll);
  FootTarget(u_r, cycle, clearance, &xr, &lr);
  // pelvis height: highest over the stance foot at mid-stance (inverted pendulum), never out of
  // the stance leg's reach
  const double stance_x = u_l < M_PI ? xl : xr;
  const double low = std::sqrt(reach * reach - half * half);
  const double high = std::sqrt(reach * reach - stance_x * stance_x);
  const double leg_vertical = 0.6 * low + 0.4 * high;
  p.pelvis_height = d.ankle_height + leg_vertical;
  LegIk(d, xl, -leg_vertical + ll, &p.angles[kHipL], &p.angles[kKneeL], &p.angles[kAnkleL]);
  LegIk(d, xr, -leg_vertical + lr, &p.angles[kHipR], &p.angles[kKneeR], &p.angles[kAnkleR]);
  // toes point down a little in late swing, heel strike flat
  if (u_l >= M_PI) p.angles[kAnkleL] += 0.25 * std::sin(u_l - M_PI);
  if (u_r >= M_PI) p.angles[kAnkleR] += 0.25 * std::sin(u_r - M_PI);
  // arms swing opposite to the legs, more with longer strides
  const double arm = 0.3 * std::clamp(cycle / 1.4, 0.5, 1.4);
  p.angles[kShLFlex] = arm * std::cos(u_l);
  p.angles[kShRFlex] = -arm * std::cos(u_l);
  p.angles[kShLAbd] = 0.08;
  p.angles[kShRAbd] = -0.08;
  p.angles[kElbowL] = -0.3 - 0.15 * std::max(0.0, -std::cos(u_l));
  p.angles[kElbowR] = -0.3 - 0.15 * std::max(0.0, std::cos(u_l));
  p.angles[kSpine] = 0.04 + 0.02 * cycle;
  p.angles[kNeck] = -0.03;
  return p;
}

JointPose SitPose(const BodyDimensions& d, double seat_height) {
  JointPose p;
  p.pelvis_height = seat_height + d.thigh_radius;
  p.pelvis_forward = -0.08;  // back on the seat, thighs over its front edge
  // thighs almost horizontal, shins reaching the floor a little ahead of the knees
  const double hip = -1.45;
  const double drop = p.pelvis_height - d.ankle_height - d.thigh * std::cos(hip);
  const double shin_angle = -std::acos(std::clamp(drop / d.shin, -1.0, 1.0));
  for (int side = 0; side < 2; ++side) {
    const int h = side ? kHipR : kHipL, k = side ? kKneeR : kKneeL, a = side ? kAnkleR : kAnkleL;
    p.angles[h] = hip;
    p.angles[k] = shin_angle - hip;
    p.angles[a] = -shin_angle;
  }
  // hands resting on the thighs
  p.angles[kShLFlex] = p.angles[kShRFlex] = -0.45;
  p.angles[kElbowL] = p.angles[kElbowR] = -0.9;
  p.angles[kShLAbd] = 0.08;
  p.angles[kShRAbd] = -0.08;
  p.angles[kSpine] = -0.05;
  return p;
}

JointPose BendPose(const BodyDimensions& d, double t) {
  JointPose p;
  // torso forward over a table or poster, hips back to balance, knees soft
  p.angles[kSpine] = 1.1 + 0.03 * std::sin(0.8 * t);
  p.angles[kNeck] = -0.45;
  p.pelvis_forward = -0.06;
  p.pelvis_height = d.hip_height * 0.985;
  // feet stay under the original standing spot: legs lean forward from the shifted pelvis
  const double drop = p.pelvis_height - d.ankle_height;
  for (int side = 0; side < 2; ++side) {
    const int h = side ? kHipR : kHipL, k = side ? kKneeR : kKneeL, a = side ? kAnkleR : kAnkleL;
    LegIk(d, 0.06, -drop, &p.angles[h], &p.angles[k], &p.angles[a]);
  }
  p.angles[kShLFlex] = p.angles[kShRFlex] = -0.9;
  p.angles[kElbowL] = p.angles[kElbowR] = -0.3;
  return p;
}

JointPose GesturePose(const BodyDimensions& d, double t) {
  JointPose p = StandPose(d, t);
  // right arm points forward and up, with a slow wave; the head follows the hand a little
  p.angles[kShRFlex] = -1.45 + 0.15 * std::sin(1.5 * t);
  p.angles[kShRAbd] = -0.3;
  p.angles[kElbowR] = -0.15;
  p.angles[kNeck] = 0.05 * std::sin(0.9 * t);
  // the other hand comes up in front of the body now and then
  p.angles[kShLFlex] = -0.35 - 0.25 * std::max(0.0, std::sin(0.5 * t));
  p.angles[kElbowL] = -0.7;
  return p;
}

JointPose Blend(const JointPose& a, const JointPose& b, double w) {
  JointPose out;
  for (size_t i = 0; i < out.angles.size(); ++i)
    out.angles[i] = a.angles[i] + w * (b.angles[i] - a.angles[i]);
  out.pelvis_height = a.pelvis_height + w * (b.pelvis_height - a.pelvis_height);
  out.pelvis_forward = a.pelvis_forward + w * (b.pelvis_forward - a.pelvis_forward);
  return out;
}

JointPose PoseOf(PoseState pose, const AgentState& s, const BodyDimensions& d, double t) {
  const double personal_t = t + 1.7 * s.id;  // people do not sway in unison
  switch (pose) {
    case PoseState::kWalk:
      return WalkPose(d, s.gait_phase, s.gait_cycle_length);
    case PoseState::kStand:
      return StandPose(d, personal_t);
    case PoseState::kSit:
      return SitPose(d, s.seat_height);
    case PoseState::kBend:
      return BendPose(d, personal_t);
    case PoseState::kGesture:
      return GesturePose(d, personal_t);
  }
  return StandPose(d, personal_t);
}

}  // namespace

double PoseTransitionTime(PoseState from, PoseState to) {
  return (from == PoseState::kSit || to == PoseState::kSit) ? 1.0 : 0.6;
}

JointPose PoseFor(const AgentState& s, const BodyDimensions& d, double t) {
  const JointPose target = PoseOf(s.pose, s, d, t);
  if (s.previous_pose == s.pose) return target;
  const double w = SmoothStep(s.pose_time / PoseTransitionTime(s.previous_pose, s.pose));
  if (w >= 1.0) return target;
  return Blend(PoseOf(s.previous_pose, s, d, t), target, w);
}

HumanoidRig::HumanoidRig(const mjModel* m, const std::string& prefix, const Appearance& a)
    : dims_(DimensionsFor(a)) {
  const int root = mj_name2id(m, mjOBJ_JOINT, (prefix + "root").c_str());
  LDT_CHECK(root >= 0, "model has no joint " << prefix << "root");
  root_qpos_ = m->jnt_qposadr[root];
  for (int i = 0; i < kHumanoidJointCount; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, (prefix + kHumanoidJoints[i]).c_str());
    LDT_CHECK(j >= 0, "model has no joint " << prefix << kHumanoidJoints[i]);
    joint_qpos_[i] = m->jnt_qposadr[j];
  }
}

void HumanoidRig::Apply(const AgentState& s, double t, mjData* d) const {
  mjtNum* q = d->qpos + root_qpos_;
  if (!s.present) {
    // parked beyond every camera's far plane
    q[0] = 1000.0 + 3.0 * s.id;
    q[1] = 1000.0;
    q[2] = -100.0;
    q[3] = 1;
    q[4] = q[5] = q[6] = 0;
    return;
  }
  const JointPose pose = PoseFor(s, dims_, t);
  q[0] = s.x + pose.pelvis_forward * std::cos(s.yaw);
  q[1] = s.y + pose.pelvis_forward * std::sin(s.yaw);
  q[2] = pose.pelvis_height;
  q[3] = std::cos(0.5 * s.yaw);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(0.5 * s.yaw);
  for (int i = 0; i < kHumanoidJointCount; ++i) d->qpos[joint_qpos_[i]] = pose.angles[i];
}

}  // namespace ldt::sim
