#pragma once
// Per camera, per person ground truth from the simulator: amodal ("full") box from the projected
// geometry, visible box from the id render, visibility from surface sample points (inside the
// image and not hidden, by depth and id test), the occluder of hidden points and the distance.
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "sim/crowd/agent_state.h"
#include "sim/ground_truth/camera_view.h"
#include "sim/ground_truth/image_appearance.h"
#include "sim/render/renderer.h"
#include "sim/world/world_builder.h"

namespace ldt::sim {

/// An image box by its corners, px (x2 >= x1, y2 >= y1 for a non-empty box).
struct PixelBox {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  double Width() const { return x2 - x1; }
  double Height() const { return y2 - y1; }
  bool Empty() const { return x2 <= x1 || y2 <= y1; }
};

/// What hides a person's hidden sample points.
enum class Occluder { kNone, kPerson, kScene, kRobot, kBorder };

/// Lower-case occluder name ("none", "person", "scene", "robot", "border").
const char* OccluderName(Occluder occluder);

/// Ground truth of one person in one camera at one frame.
struct PersonTruth {
  int id = 0;
  PixelBox full_box;     // amodal, clipped to the image
  PixelBox visible_box;  // bounding box of the person's pixels (empty when none)
  int visible_pixels = 0;
  double visibility = 0;  // fraction of surface samples in the image and unoccluded, [0, 1]
  Occluder occluder = Occluder::kNone;  // majority cause among the hidden samples
  int occluder_person = 0;              // id of the occluding person when occluder == kPerson
  double occluded_by_person = 0, occluded_by_scene = 0, truncated = 0;  // fractions of samples
  double distance_m = 0;  // camera centre to the person's pelvis
  PoseState pose = PoseState::kStand;
  ImageAppearance appearance;  // what the final (sensor) image shows of the person; filled by
                               // Simulation::RenderCameras after the camera model
};

struct GroundTruthConfig {
  double depth_tolerance_m =
      0.04;  // a sample is hidden when the rendered depth is this much nearer
  double min_person_depth_m = 0.25;  // a person whose pelvis is nearer than this (along the viewing
                                     // direction) is beside or behind the camera: absent for it
};

/// Number of surface sample points used for a person (all geoms together).
int SurfaceSampleCount(const mjModel* model, const PersonBinding& person);

/// Fills each person's `appearance` from the final image `bgr` and the id render `geom_id` of the
/// same state (geom ids mapped to people through `world.geom_person`). No-op without ids.
void MeasurePeopleInImage(const World& world, const cv::Mat& bgr, const cv::Mat& geom_id,
                          std::vector<PersonTruth>* people,
                          const ImageAppearanceConfig& config = {});

/// Ground truth for every present person that projects into the camera (people behind it or
/// outside its view are left out). `images.geom_id` and `depth_m` must come from the same state.
std::vector<PersonTruth> ComputeGroundTruth(const mjModel* model, const mjData* data,
                                            const World& world, const CameraView& view,
                                            const CameraImages& images,
                                            const std::vector<AgentState>& agents,
                                            const GroundTruthConfig& config = {});

}  // namespace ldt::sim
