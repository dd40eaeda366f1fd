#include "sim/ground_truth/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace ldt::sim {
namespace {

using Vec3 = Eigen::Vector3d;

// fourteen unit directions: six axes and eight diagonals
const std::vector<Vec3>& SphereDirections() {
  static const std::vector<Vec3> dirs = [] {
    std::vector<Vec3> d = {Vec3(1, 0, 0),  Vec3(-1, 0, 0), Vec3(0, 1, 0),
                           Vec3(0, -1, 0), Vec3(0, 0, 1),  Vec3(0, 0, -1)};
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        for (int sz : {-1, 1}) d.push_back(Vec3(sx, sy, sz).normalized());
    return d;
  }();
  return dirs;
}

// surface sample points of geom g, in the geom's own frame
std::vector<Vec3> LocalSamples(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  std::vector<Vec3> pts;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      for (const Vec3& d : SphereDirections()) pts.push_back(s[0] * d);
      break;
    case mjGEOM_ELLIPSOID:
      for (const Vec3& d : SphereDirections())
        pts.push_back(Vec3(s[0] * d.x(), s[1] * d.y(), s[2] * d.z()));
      break;
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER: {
      const double r = s[0], hl = s[1];
      const int rings = hl > 2 * r ? 5 : 3;
      for (int k = 0; k < rings; ++k) {
        const double z = -hl + 2 * hl * k / (rings - 1);
        for (int a = 0; a < 6; ++a) {
          const double ang = a * M_PI / 3 + (k % 2) * M_PI / 6;
          pts.push_back(Vec3(r * std::cos(ang), r * std::sin(ang), z));
        }
      }
      const double cap = m->geom_type[g] == mjGEOM_CAPSULE ? r : 0.0;
      pts.push_back(Vec3(0, 0, hl + cap));
      pts.push_back(Vec3(0, 0, -hl - cap));
      break;
    }
    case mjGEOM_BOX:
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
          Vec3 p = Vec3::Zero();
          p[axis] = sign * s[axis];
          pts.push_back(p);
        }
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          for (int sz : {-1, 1}) pts.push_back(0.95 * Vec3(sx * s[0], sy * s[1], sz * s[2]));
      break;
    default:
      pts.push_back(Vec3::Zero());
  }
  return pts;
}

struct GeomPose {
  Vec3 pos;
  Eigen::Matrix3d rot;
};

GeomPose PoseOf(const mjData* d, int g) {
  GeomPose p;
  p.pos = Eigen::Map<const Vec3>(d->geom_xpos + 3 * g);
  p.rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
  return p;
}

// grows `box` by the projection of a sphere (centre c_W, radius r), using its depth at the
// centre; a sphere reaching behind the near plane is left to its surface samples instead
bool AddSphere(const CameraView& view, const Vec3& c_W, double r, PixelBox* box, bool* any) {
  double depth = 0;
  const Eigen::Vector2d uv = view.Project(c_W, &depth);
  if (depth - r <= view.near) return false;
  const double rx = view.fx * r / depth, ry = view.fy * r / depth;
  if (!*any) {
    *box = PixelBox{uv.x() - rx, uv.y() - ry, uv.x() + rx, uv.y() + ry};
    *any = true;
    return true;
  }
  box->x1 = std::min(box->x1, uv.x() - rx);
  box->y1 = std::min(box->y1, uv.y() - ry);
  box->x2 = std::max(box->x2, uv.x() + rx);
  box->y2 = std::max(box->y2, uv.y() + ry);
  return true;
}

void AddPoint(const CameraView& view, const Vec3& p_W, PixelBox* box, bool* any) {
  double depth = 0;
  const Eigen::Vector2d uv = view.Project(p_W, &depth);
  if (depth <= view.near) return;
  if (!*any) {
    *box = PixelBox{uv.x(), uv.y(), uv.x(), uv.y()};
    *any = true;
    return;
  }
  box->x1 = std::min(box->x1, uv.x());
  box->y1 = std::min(box->y1, uv.y());
  box->x2 = std::max(box->x2, uv.x());
  box->y2 = std::max(box->y2, uv.y());
}

// amodal box of one geom's projected geometry
void AddGeomExtent(const mjModel* m, const mjData* d, int g, const CameraView& view, PixelBox* box,
                   bool* any) {
  const GeomPose pose = PoseOf(d, g);
  const mjtNum* s = m->geom_size + 3 * g;
  bool exact = false;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      exact = AddSphere(view, pose.pos, s[0], box, any);
      break;
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER: {
      const Vec3 axis = pose.rot.col(2);
      PixelBox ends = *box;
      bool ends_any = *any;
      exact = AddSphere(view, pose.pos + s[1] * axis, s[0], &ends, &ends_any) &&
              AddSphere(view, pose.pos - s[1] * axis, s[0], &ends, &ends_any);
      if (exact) {
        *box = ends;
        *any = ends_any;
      }
      break;
    }
    default:
      break;
  }
  // boxes, ellipsoids and geoms cut by the near plane: the surface samples in front of it
  if (!exact)
    for (const Vec3& p : LocalSamples(m, g)) AddPoint(view, pose.pos + pose.rot * p, box, any);
}

PixelBox Clip(const PixelBox& b, int width, int height) {
  return PixelBox{std::clamp(b.x1, 0.0, double(width)), std::clamp(b.y1, 0.0, double(height)),
                  std::clamp(b.x2, 0.0, double(width)), std::clamp(b.y2, 0.0, double(height))};
}

}  // namespace

const char* OccluderName(Occluder o) {
  switch (o) {
    case Occluder::kNone:
      return "none";
    case Occluder::kPerson:
      return "person";
    case Occluder::kScene:
      return "scene";
    case Occluder::kRobot:
      return "robot";
    case Occluder::kBorder:
      return "border";
  }
  return "none";
}

int SurfaceSampleCount(const mjModel* model, const PersonBinding& person) {
  int n = 0;
  for (int g : person.geoms) n += static_cast<int>(LocalSamples(model, g).size());
  return n;
}

namespace {

// the bounding rectangle and pixel count of one person in the id image
struct PixelStats {
  int x1 = 1 << 30, y1 = 1 << 30, x2 = -1, y2 = -1, count = 0;
};

// visible boxes: one pass over the id image, per person id
std::unordered_map<int, PixelStats> VisiblePixels(const World& world, const CameraImages& images) {
  std::unordered_map<int, PixelStats> pixels;
  if (images.geom_id.empty()) return pixels;
  for (int r = 0; r < images.geom_id.rows; ++r) {
    const int* row = images.geom_id.ptr<int>(r);
    for (int c = 0; c < images.geom_id.cols; ++c) {
      const int g = row[c];
      if (g < 0 || world.geom_person[g] == 0) continue;
      PixelStats& s = pixels[world.geom_person[g]];
      s.x1 = std::min(s.x1, c);
      s.y1 = std::min(s.y1, r);
      s.x2 = std::max(s.x2, c);
      s.y2 = std::max(s.y2, r);
      ++s.count;
    }
  }
  return pixels;
}

// what became of a person's surface samples in one camera
struct SampleCounts {
  int total = 0, visible = 0, by_person = 0, by_scene = 0, by_robot = 0, border = 0;
  std::map<int, int> occluding_people;  // person id -> samples it hides
};

// visibility: surface samples inside the image and not hidden by something nearer
SampleCounts CountSurfaceSamples(const mjModel* m, const mjData* d, const World& world,
                                 const CameraView& view, const CameraImages& images,
                                 const PersonBinding& person, const GroundTruthConfig& config) {
  const bool have_ids = !images.geom_id.empty();
  SampleCounts n;
  for (int g : person.geoms) {
    const GeomPose pose = PoseOf(d, g);
    for (const Vec3& local : LocalSamples(m, g)) {
      ++n.total;
      double depth = 0;
      const Eigen::Vector2d uv = view.Project(pose.pos + pose.rot * local, &depth);
      const int u = static_cast<int>(std::floor(uv.x())), v = static_cast<int>(std::floor(uv.y()));
      if (depth <= view.near || u < 0 || v < 0 || u >= view.width || v >= view.height) {
        ++n.border;
        continue;
      }
      const int seen = have_ids ? images.geom_id.at<int>(v, u) : -1;
      if (seen >= 0 && world.geom_person[seen] == person.id) {
        ++n.visible;  // the person's own surface (self-occlusion is not occlusion)
        continue;
      }
      const float rendered = images.depth_m.at<float>(v, u);
      if (rendered >= depth - config.depth_tolerance_m || seen < 0) {
        ++n.visible;
        continue;
      }
      switch (world.geom_owner[seen]) {
        case GeomOwner::kPerson:
          ++n.by_person;
          ++n.occluding_people[world.geom_person[seen]];
          break;
        case GeomOwner::kRobot:
          ++n.by_robot;
          break;
        case GeomOwner::kScene:
          ++n.by_scene;
          break;
      }
    }
  }
  return n;
}

// the visibility fractions and the main occluder from the sample counts
void SetVisibility(const SampleCounts& n, PersonTruth* t) {
  const int total = n.total;
  t->visibility = total > 0 ? double(n.visible) / total : 0.0;
  t->occluded_by_person = total > 0 ? double(n.by_person) / total : 0.0;
  t->occluded_by_scene = total > 0 ? double(n.by_scene + n.by_robot) / total : 0.0;
  t->truncated = total > 0 ? double(n.border) / total : 0.0;
  const int hidden_max = std::max({n.by_person, n.by_scene, n.by_robot, n.border});
  if (n.visible == total || hidden_max == 0) {
    t->occluder = Occluder::kNone;
  } else if (hidden_max == n.by_person) {
    t->occluder = Occluder::kPerson;
    t->occluder_person = std::max_element(n.occluding_people.begin(), n.occluding_people.end(),
                                          [](auto& a, auto& b) { return a.second < b.second; })
                             ->first;
  } else if (hidden_max == n.by_scene) {
    t->occluder = Occluder::kScene;
  } else if (hidden_max == n.border) {
    t->occluder = Occluder::kBorder;
  } else {
    t->occluder = Occluder::kRobot;
  }
}

}  // namespace

std::vector<PersonTruth> ComputeGroundTruth(const mjModel* m, const mjData* d, const World& world,
                                            const CameraView& view, const CameraImages& images,
                                            const std::vector<AgentState>& agents,
                                            const GroundTruthConfig& config) {
  std::unordered_map<int, const AgentState*> agent_by_id;
  for (const auto& a : agents) agent_by_id[a.id] = &a;
  const std::unordered_map<int, PixelStats> pixels = VisiblePixels(world, images);

  std::vector<PersonTruth> out;
  for (const PersonBinding& person : world.people) {
    auto it = agent_by_id.find(person.id);
    if (it == agent_by_id.end() || !it->second->present) continue;

    // people beside or behind the camera are absent for it
    double pelvis_depth = 0;
    view.Project(Eigen::Map<const Vec3>(d->xpos + 3 * person.root_body), &pelvis_depth);
    if (pelvis_depth < config.min_person_depth_m) continue;

    // amodal box from the projected geometry
    PixelBox full;
    bool any = false;
    for (int g : person.geoms) AddGeomExtent(m, d, g, view, &full, &any);
    if (!any) continue;  // entirely behind the camera
    const PixelBox clipped = Clip(full, view.width, view.height);
    if (clipped.Empty()) continue;  // outside the field of view

    PersonTruth t;
    t.id = person.id;
    t.full_box = clipped;
    const auto px = pixels.find(person.id);
    if (px != pixels.end()) {
      t.visible_box = PixelBox{double(px->second.x1), double(px->second.y1),
                               double(px->second.x2 + 1), double(px->second.y2 + 1)};
      t.visible_pixels = px->second.count;
    }
    SetVisibility(CountSurfaceSamples(m, d, world, view, images, person, config), &t);
    const Vec3 pelvis = Eigen::Map<const Vec3>(d->xpos + 3 * person.root_body);
    t.distance_m = (pelvis - view.position_W).norm();
    t.pose = it->second->pose;
    out.push_back(t);
  }
  return out;
}

void MeasurePeopleInImage(const World& world, const cv::Mat& bgr, const cv::Mat& geom_id,
                          std::vector<PersonTruth>* people, const ImageAppearanceConfig& config) {
  if (geom_id.empty() || people->empty()) return;
  // person id per pixel (0: not a person)
  cv::Mat person_id(geom_id.size(), CV_32S);
  for (int r = 0; r < geom_id.rows; ++r) {
    const int* g = geom_id.ptr<int>(r);
    int* out = person_id.ptr<int>(r);
    for (int c = 0; c < geom_id.cols; ++c)
      out[c] = g[c] >= 0 && g[c] < static_cast<int>(world.geom_person.size())
                   ? world.geom_person[g[c]]
                   : 0;
  }
  const double noise = EstimateImageNoise(bgr, config);
  for (PersonTruth& p : *people) {
    if (p.visible_pixels <= 0 || p.visible_box.Empty()) {
      p.appearance = ImageAppearance{};
      continue;
    }
    const cv::Rect box(static_cast<int>(p.visible_box.x1), static_cast<int>(p.visible_box.y1),
                       static_cast<int>(p.visible_box.Width()),
                       static_cast<int>(p.visible_box.Height()));
    p.appearance = MeasureImageAppearance(bgr, person_id, p.id, box, noise, config);
  }
}

}  // namespace ldt::sim
