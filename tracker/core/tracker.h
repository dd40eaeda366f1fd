#pragma once
// The one tracker interface: frames in order, tracks out.
#include <string>
#include <vector>

#include "tracker/core/types.h"

namespace ldt::tracker {

/// A multi-object tracker. Call Update once per frame, in frame order; Reset starts a new sequence.
class Tracker {
 public:
  virtual ~Tracker() = default;
  /// Consumes one frame and returns the tracks reported for it (ids >= 1, boxes in px).
  virtual std::vector<Track> Update(const FrameInput& frame) = 0;
  /// Short lowercase name as accepted by MakeTracker ("sort", "deepsort", ...).
  virtual std::string Name() const = 0;
  /// Forgets all tracks and restarts ids at 1 (for the next sequence).
  virtual void Reset() = 0;
};

}  // namespace ldt::tracker
