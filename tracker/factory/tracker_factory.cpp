#include "tracker/factory/tracker_factory.h"

#include <filesystem>

#include "tracker/ldtrack/ld_tracker.h"

#include "common/error.h"
#include "common/text.h"
#include "tracker/bytetrack/bytetrack_tracker.h"
#include "tracker/deepsort/deepsort_tracker.h"
#include "tracker/reid/embedder_factory.h"
#include "tracker/runtime/compute_device.h"
#include "tracker/sort/sort_tracker.h"

namespace ldt::tracker {

bool TrackerNeedsImages(const std::string& name) {
  return name == "deepsort" || name == "ldtrack";
}

std::vector<std::string> TrackerNames() {
  return {"sort", "deepsort", "bytetrack", "ldtrack"};
}

std::unique_ptr<Tracker> MakeTracker(const std::string& name, const TrackerConfigs& configs) {
  if (name == "sort") return std::make_unique<SortTracker>(configs.sort);
  if (name == "bytetrack") return std::make_unique<ByteTracker>(configs.bytetrack);
  if (name == "deepsort") {
    configs.deepsort.Validate();
    return std::make_unique<DeepSortTracker>(configs.deepsort,
                                             MakeEmbedder(configs.deepsort.reid_weights));
  }
  if (name == "ldtrack") {
    const std::filesystem::path weights = ldtrack::WeightsOrDefault(configs.ldtrack_weights);
    if (!std::filesystem::exists(weights))
      throw InputError(weights.string() +
                       ": LDTrack weights not found (train them with `ldtrack train`)");
    return std::make_unique<ldtrack::LdTracker>(weights, ComputeDevice(), configs.ldtrack_seed,
                                                &configs.ldtrack);
  }
  const std::string valid = Join(TrackerNames(), ", ");
  throw InputError("unknown tracker '" + name + "' (valid trackers: " + valid + ")");
}

}  // namespace ldt::tracker
