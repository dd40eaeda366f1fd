#pragma once
// Chooses DeepSORT's embedder: the ReidNet CNN when a weights file is given, else the colour
// histogram (the documented fallback, needing no training).
#include <memory>
#include <string>

#include "tracker/reid/embedder.h"

namespace ldt::tracker {

/// The committed ReidNet weights: <source root>/tracker/reid/weights/reid_small.pt.
std::string DefaultReidWeightsPath();

/// Empty `reid_weights`: ColorHistogramEmbedder. "default": the committed weights when that file
/// exists, else the colour histogram (with a note on stderr, once per process). Otherwise a
/// ReidNet loaded from that file; throws ldt::InputError naming the file if missing or unreadable.
std::unique_ptr<Embedder> MakeEmbedder(const std::string& reid_weights);

/// A ReidNet embedder loaded from a torch::save file (defined beside ReidNet).
std::unique_ptr<Embedder> MakeReidNetEmbedder(const std::string& weights_path);

}  // namespace ldt::tracker
