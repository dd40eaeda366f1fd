#include "tracker/reid/reid_dataset.h"

#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "motchallenge/mot_file.h"
#include "motchallenge/sequence_folders.h"
#include "tracker/core/box.h"

namespace ldt::tracker {
namespace {

struct GtRow {
  int frame;
  int id;
  Box box;  // px
};

std::string FrameFileName(int frame) {
  std::ostringstream os;
  os.width(6);
  os.fill('0');
  os << frame;
  return os.str() + ".jpg";
}

}  // namespace

void ReidDatasetConfig::Validate() const {
  if (!(min_visibility >= 0.0 && min_visibility <= 1.0))
    throw InputError("reid_dataset.min_visibility must be in [0, 1]");
  if (frame_stride < 1) throw InputError("reid_dataset.frame_stride must be >= 1");
  if (max_samples_per_identity < 0)
    throw InputError("reid_dataset.max_samples_per_identity must be >= 0");
  if (crop_height < 8 || crop_width < 8)
    throw InputError("reid_dataset.crop_height and crop_width must be >= 8");
}

std::vector<ReidSample> LoadMotReidSamples(const std::vector<std::filesystem::path>& sequence_dirs,
                                           const ReidDatasetConfig& config) {
  config.Validate();
  std::vector<ReidSample> samples;
  std::map<std::pair<size_t, int>, int> labels;  // (sequence index, gt id) -> identity
  std::map<int, int> per_identity;
  for (size_t s = 0; s < sequence_dirs.size(); ++s) {
    const std::filesystem::path& dir = sequence_dirs[s];
    if (!std::filesystem::is_directory(dir))
      throw InputError(dir.string() + ": not a sequence folder");
    const std::filesystem::path gt_path = mot::GroundTruthPath(dir);
    if (!std::filesystem::exists(gt_path)) throw InputError(gt_path.string() + ": file missing");

    // read and filter the ground-truth rows
    std::map<int, std::vector<GtRow>> rows_by_frame;
    const mot::MotFile gt = mot::ReadMotFile(gt_path, mot::MotFileKind::kGroundTruth);
    for (const mot::MotRow& row : gt.rows) {
      if (row.object_class != config.person_class || row.visibility < config.min_visibility)
        continue;
      if (row.box.height < config.min_height_px || row.box.width < 1.0) continue;
      if ((row.frame - 1) % config.frame_stride != 0) continue;
      rows_by_frame[row.frame].push_back(GtRow{row.frame, static_cast<int>(row.id), row.box});
    }

    // crop each kept row from its frame image
    for (const auto& [frame, rows] : rows_by_frame) {
      const std::filesystem::path image_path = dir / "img1" / FrameFileName(frame);
      const cv::Mat image = cv::imread(image_path.string(), cv::IMREAD_COLOR);
      if (image.empty()) throw InputError(image_path.string() + ": cannot read image");
      for (const GtRow& r : rows) {
        const PixelRect px = CoveringPixels(r.box, image.cols, image.rows);
        if (px.Width() < 2 || px.Height() < 2) continue;
        const auto key = std::make_pair(s, r.id);
        auto it = labels.find(key);
        if (it == labels.end()) it = labels.emplace(key, static_cast<int>(labels.size())).first;
        const int identity = it->second;
        if (config.max_samples_per_identity > 0 &&
            per_identity[identity] >= config.max_samples_per_identity)
          continue;
        ++per_identity[identity];
        ReidSample sample;
        cv::resize(image(cv::Rect(px.x1, px.y1, px.Width(), px.Height())), sample.crop,
                   cv::Size(config.crop_width, config.crop_height), 0, 0, cv::INTER_LINEAR);
        sample.identity = identity;
        samples.push_back(std::move(sample));
      }
    }
  }
  return samples;
}

}  // namespace ldt::tracker
