#pragma once
// Deterministic synthetic detection sequences for tracker tests and benchmarks: people moving on
// straight lines at constant velocity, with a small reproducible jitter (no random generator, so
// the golden files do not depend on a standard library's distributions).
#include <vector>

#include "tracker/core/types.h"

namespace ldt::tracker::testing {

/// One person's straight-line motion: box at frame 0 and velocity in px/frame.
struct LinearPerson {
  int id;
  Box start;
  double vx;
  double vy;
  std::vector<float> embedding;  // attached to every detection (may be empty)
};

/// The person's box at `frame`, with a jitter of at most 1 px that depends on (frame, id) only.
inline Box PersonBox(const LinearPerson& p, int frame) {
  const double jx = ((frame * 7 + p.id * 3) % 5 - 2) * 0.5;
  const double jy = ((frame * 3 + p.id * 5) % 5 - 2) * 0.25;
  return Box{p.start.left + p.vx * frame + jx, p.start.top + p.vy * frame + jy, p.start.width,
             p.start.height};
}

/// Detections of all people in `frame` with score `score`.
inline std::vector<Detection> PeopleDetections(const std::vector<LinearPerson>& people, int frame,
                                               double score = 0.9) {
  std::vector<Detection> out;
  for (const LinearPerson& p : people)
    out.push_back(Detection{PersonBox(p, frame), score, 1, p.embedding});
  return out;
}

}  // namespace ldt::tracker::testing
