#pragma once
// `ldtrack train-reid --check`: the separation of ReidNet's embeddings and of the colour-histogram
// baseline on held-out person crops, pairs formed within each sequence (one camera), as DeepSORT
// compares them.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "tracker/reid/embedding_separation.h"
#include "tracker/reid/reid_dataset.h"
#include "tracker/reid/reid_net.h"

namespace ldt::tracker {

/// What the check measured.
struct ReidCheckResult {
  SeparationStats reid_net, color_histogram;
  size_t crops = 0;             // crops used (at most 600 per sequence, a seeded subset)
  size_t identity_cameras = 0;  // identities summed over sequences
  size_t sequences = 0;
};

/// Embeds the crops of each sequence (LoadMotReidSamples with `dataset`; a fixed random subset of
/// 600 per sequence drawn from `seed`) with `net` and with the colour histogram. InputError when
/// no sequence has a crop.
ReidCheckResult CheckReidEmbeddings(ReidNet& net,
                                    const std::vector<std::filesystem::path>& sequences,
                                    const ReidDatasetConfig& dataset, uint64_t seed);

}  // namespace ldt::tracker
