#include "tracker/reid/reid_check.h"

#include <algorithm>
#include <random>
#include <set>

#include "common/error.h"
#include "tracker/reid/color_histogram_embedder.h"

namespace ldt::tracker {

ReidCheckResult CheckReidEmbeddings(ReidNet& net,
                                    const std::vector<std::filesystem::path>& sequences,
                                    const ReidDatasetConfig& dataset, uint64_t seed) {
  std::vector<double> reid_same, reid_diff, hist_same, hist_diff;
  ColorHistogramEmbedder histogram{ColorHistogramConfig{}};
  torch::NoGradGuard no_grad;
  net->eval();
  ReidCheckResult result;
  result.sequences = sequences.size();
  for (const std::filesystem::path& seq : sequences) {
    std::vector<ReidSample> samples = LoadMotReidSamples({seq}, dataset);
    // a fixed random subset keeps the pair count bounded
    std::mt19937_64 rng(seed);
    std::shuffle(samples.begin(), samples.end(), rng);
    if (samples.size() > 600) samples.resize(600);
    std::vector<int> ids;
    std::vector<cv::Mat> crops;
    for (const auto& s : samples) {
      ids.push_back(s.identity);
      crops.push_back(s.crop);
    }
    std::vector<std::vector<float>> reid, hist;
    for (size_t start = 0; start < crops.size(); start += 128) {
      const std::vector<cv::Mat> part(crops.begin() + start,
                                      crops.begin() + std::min(crops.size(), start + 128));
      const torch::Tensor e = net->forward(CropImagesToTensor(part)).contiguous();
      const float* p = e.data_ptr<float>();
      for (size_t k = 0; k < part.size(); ++k)
        reid.emplace_back(p + k * e.size(1), p + (k + 1) * e.size(1));
    }
    for (const cv::Mat& c : crops)
      hist.push_back(histogram.Embed(c, {Box{0, 0, double(c.cols), double(c.rows)}})[0]);
    AddPairDistances(reid, ids, &reid_same, &reid_diff);
    AddPairDistances(hist, ids, &hist_same, &hist_diff);
    result.crops += crops.size();
    result.identity_cameras += std::set<int>(ids.begin(), ids.end()).size();
  }
  if (result.crops == 0) throw InputError("--check: no crops in the check sequences");
  result.reid_net = Separation(std::move(reid_same), std::move(reid_diff));
  result.color_histogram = Separation(std::move(hist_same), std::move(hist_diff));
  return result;
}

}  // namespace ldt::tracker
