#pragma once
// The zoomed-crop pass of LDTrack's inference (tracking.zoom_crop): the frame's centre, cut out
// and magnified to the network's input size, is detected in a second pass, and its box queries
// join the frame's. People a few px wide at the input size are then twice (or more) as large.
#include <vector>

#include "tracker/ldtrack/track_manager.h"

namespace ldt::tracker::ldtrack {

/// A crop of a frame, px: its top-left corner and size.
struct CropRect {
  int left = 0, top = 0, width = 0, height = 0;
};

/// The centred crop of a `width` x `height` px frame whose sides are `share` (in (0, 1)) of the
/// frame's, rounded to whole px (at least 1 px).
CropRect CentredCrop(int width, int height, double share);

/// The box queries of a pass over `crop` (boxes in px of the crop) in px of the frame. A box
/// within `edge_px` of any side of the crop is dropped (a person the crop cuts in two), and so is
/// a box with score <= `min_score` (tracking.zoom_sigma); the others keep their score and
/// embedding.
std::vector<QueryOutput> CropBoxesInFrame(std::vector<QueryOutput> boxes, const CropRect& crop,
                                          double edge_px, double min_score = 0.0);

}  // namespace ldt::tracker::ldtrack
