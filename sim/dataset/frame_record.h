#pragma once
// Everything a dataset writer keeps about one camera at one frame (besides the image): the
// camera's intrinsics and pose, the lighting level and every person's ground truth.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/ground_truth/ground_truth.h"

namespace ldt::sim {

struct FrameRecord {
  int frame = 1;                          // MOTChallenge frame number (from 1)
  double time_s = 0;                      // simulated time
  double lighting = 1;                    // ceiling light scale at this frame
  double fx = 0, fy = 0, cx = 0, cy = 0;  // px
  double cam_pos[3] = {0, 0, 0};          // camera centre in the world, m
  double cam_quat_wxyz[4] = {1, 0, 0,
                             0};  // optical frame (z forward, x right, y down) in the world
  std::vector<PersonTruth> people;
};

/// Builds a record from a rendered camera frame.
FrameRecord MakeFrameRecord(int frame, double time_s, double lighting, const CameraView& view,
                            const std::vector<PersonTruth>& people);

/// One-line JSON form (used by the resumable progress log).
nlohmann::json ToJson(const FrameRecord& record);

/// Inverse of ToJson; throws nlohmann::json::exception on malformed input.
FrameRecord FrameRecordFromJson(const nlohmann::json& j);

}  // namespace ldt::sim
