#include "tracker/core/tracker_factory.h"

#include "common/error.h"
#include "tracker/bytetrack/bytetrack_tracker.h"
#include "tracker/deepsort/deepsort_tracker.h"
#include "tracker/reid/embedder_factory.h"
#include "tracker/sort/sort_tracker.h"

namespace ldt::tracker {

std::vector<std::string> TrackerNames() { return {"sort", "deepsort", "bytetrack"}; }

std::unique_ptr<Tracker> MakeTracker(const std::string& name, const TrackerConfigs& configs) {
  if (name == "sort") return std::make_unique<SortTracker>(configs.sort);
  if (name == "bytetrack") return std::make_unique<ByteTracker>(configs.bytetrack);
  if (name == "deepsort") {
    configs.deepsort.Validate();
    return std::make_unique<DeepSortTracker>(configs.deepsort,
                                             MakeEmbedder(configs.deepsort.reid_weights));
  }
  std::string valid;
  for (const std::string& n : TrackerNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown tracker '" + name + "' (valid trackers: " + valid + ")");
}

}  // namespace ldt::tracker
