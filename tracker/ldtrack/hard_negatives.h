#pragma once
// Hard-negative box proposals for training (not in the paper). The decoder learns to score a box
// low only for the kinds of boxes it is shown; noised ground truth and N(0.5, 1/6) padding rarely
// look like the false tracks seen in crowds: a box over two overlapping people, or over part of
// one. These are such boxes, fed as extra box queries in the padding slots so the set prediction
// loss labels whatever they become background unless the Hungarian matching picks them.
#include <torch/torch.h>

#include <random>

namespace ldt::tracker::ldtrack {

/// Up to `count` hard-negative boxes for one frame whose people are `gt` [M, 4] (normalised
/// cxcywh, any device). Half of them (rounded up) are the union boxes of two people standing
/// close (their boxes intersect once each is widened by half its width on both sides), picked at
/// random without repetition; the rest (and any union shortfall) are
/// fragments of one person: its top, bottom, left or right part covering 25-45% of its box.
/// Every returned box overlaps every ground-truth box by IoU < max_iou. Returns [K, 4] normalised
/// cxcywh on the CPU (float), K <= count (fewer when too few candidates pass). Draws from rng only
/// when count > 0 and M > 0.
torch::Tensor HardNegativeBoxes(const torch::Tensor& gt, int count, double max_iou,
                                std::mt19937_64& rng);

}  // namespace ldt::tracker::ldtrack
