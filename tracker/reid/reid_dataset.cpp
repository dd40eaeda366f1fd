#include "tracker/reid/reid_dataset.h"

#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"

namespace ldt::tracker {
namespace {

struct GtRow {
  int frame;
  int id;
  double left, top, width, height;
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
    const std::filesystem::path gt_path = dir / "gt" / "gt.txt";
    if (!std::filesystem::exists(gt_path)) throw InputError(gt_path.string() + ": file missing");

    // parse and filter the ground-truth rows
    std::map<int, std::vector<GtRow>> rows_by_frame;
    const std::vector<std::string> lines = Split(ReadFile(gt_path), '\n');
    for (size_t n = 0; n < lines.size(); ++n) {
      const std::string line = Trim(lines[n]);
      if (line.empty()) continue;
      const std::vector<std::string> f = Split(line, ',');
      const std::string where = gt_path.string() + ":" + std::to_string(n + 1);
      if (f.size() < 9)
        throw InputError(where + ": expected 9 fields (frame,id,left,top,width,height,conf,class," +
                         "visibility), got " + std::to_string(f.size()));
      static const char* kNames[9] = {"frame", "id",   "left",  "top",       "width",
                                      "height", "conf", "class", "visibility"};
      double v[9];
      for (int k = 0; k < 9; ++k) {
        const auto parsed = ParseDouble(f[k]);
        if (!parsed || !std::isfinite(*parsed))
          throw InputError(where + ": field '" + kNames[k] + "' is not a number: '" + f[k] + "'");
        v[k] = *parsed;
      }
      if (static_cast<int>(v[7]) != config.person_class || v[8] < config.min_visibility) continue;
      if (v[5] < config.min_height_px || v[4] < 1.0) continue;
      const int frame = static_cast<int>(v[0]);
      if ((frame - 1) % config.frame_stride != 0) continue;
      rows_by_frame[frame].push_back(GtRow{frame, static_cast<int>(v[1]), v[2], v[3], v[4], v[5]});
    }

    // crop each kept row from its frame image
    for (const auto& [frame, rows] : rows_by_frame) {
      const std::filesystem::path image_path = dir / "img1" / FrameFileName(frame);
      const cv::Mat image = cv::imread(image_path.string(), cv::IMREAD_COLOR);
      if (image.empty()) throw InputError(image_path.string() + ": cannot read image");
      for (const GtRow& r : rows) {
        const int x1 = std::max(0, static_cast<int>(std::floor(r.left)));
        const int y1 = std::max(0, static_cast<int>(std::floor(r.top)));
        const int x2 = std::min(image.cols, static_cast<int>(std::ceil(r.left + r.width)));
        const int y2 = std::min(image.rows, static_cast<int>(std::ceil(r.top + r.height)));
        if (x2 - x1 < 2 || y2 - y1 < 2) continue;
        const auto key = std::make_pair(s, r.id);
        auto it = labels.find(key);
        if (it == labels.end()) it = labels.emplace(key, static_cast<int>(labels.size())).first;
        const int identity = it->second;
        if (config.max_samples_per_identity > 0 &&
            per_identity[identity] >= config.max_samples_per_identity)
          continue;
        ++per_identity[identity];
        ReidSample sample;
        cv::resize(image(cv::Rect(x1, y1, x2 - x1, y2 - y1)), sample.crop,
                   cv::Size(config.crop_width, config.crop_height), 0, 0, cv::INTER_LINEAR);
        sample.identity = identity;
        samples.push_back(std::move(sample));
      }
    }
  }
  return samples;
}

}  // namespace ldt::tracker
