#include "tracker/reid/embedder_factory.h"

#include <atomic>
#include <filesystem>
#include <iostream>

#include "tracker/reid/color_histogram_embedder.h"

namespace ldt::tracker {

std::string DefaultReidWeightsPath() {
  return (std::filesystem::path(LDTRACK_SOURCE_ROOT_DIR) / "tracker/reid/weights/reid_small.pt")
      .string();
}

std::unique_ptr<Embedder> MakeEmbedder(const std::string& reid_weights) {
  if (reid_weights.empty()) return std::make_unique<ColorHistogramEmbedder>(ColorHistogramConfig{});
  if (reid_weights == "default") {
    const std::string path = DefaultReidWeightsPath();
    if (std::filesystem::exists(path)) return MakeReidNetEmbedder(path);
    static std::atomic<bool> noted{false};
    if (!noted.exchange(true))
      std::cerr << "note: " << path << " not found; DeepSORT uses the colour-histogram embedding\n";
    return std::make_unique<ColorHistogramEmbedder>(ColorHistogramConfig{});
  }
  return MakeReidNetEmbedder(reid_weights);
}

}  // namespace ldt::tracker
