// `ldtrack train-reid`: trains DeepSORT's re-identification CNN (ReidNet) on person crops of
// sequences written by `ldtrack generate` (identities from the simulator), and measures how well
// embeddings separate identities on held-out crops.
#include <ATen/Parallel.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/text.h"
#include "motchallenge/sequence_folders.h"
#include "scenarios/cli/commands.h"
#include "tracker/reid/color_histogram_embedder.h"
#include "tracker/reid/reid_dataset.h"
#include "tracker/reid/reid_net.h"
#include "tracker/runtime/compute_threads.h"

namespace ldt::cli {
namespace {
namespace fs = std::filesystem;

struct TrainReidArgs {
  std::vector<std::string> data;
  std::vector<std::string> check;
  std::string output;
  std::string weights;  // check only: evaluate these weights instead of training
  int steps = 3000;
  int batch = 64;
  double lr = 1e-3;
  uint64_t seed = 1;
  int frame_stride = 2;
  double min_visibility = 0.5;
  int max_per_identity = 0;
  int threads = 0;
  bool quiet = false;
};

// a sequence folder itself (<dir>/gt/gt.txt) or the sequence folders directly inside it
std::vector<fs::path> SequenceFolders(const std::vector<std::string>& dirs, const std::string& option) {
  std::vector<fs::path> out;
  for (const std::string& d : dirs) {
    try {
      const std::vector<fs::path> found = mot::FindSequenceFolders(d, {"gt/gt.txt"});
      out.insert(out.end(), found.begin(), found.end());
    } catch (const InputError& e) {
      throw InputError(option + " " + e.what());
    }
  }
  return out;
}

struct SeparationStats {
  double same = 0, different = 0;  // mean cosine distance of same-id and different-id pairs
  double auc = 0;                  // P(d_same < d_different) over all pairs (ties count half)
  long long same_pairs = 0, different_pairs = 0;
};

// cosine distances of all pairs of one sequence's crops, split by identity
void AddPairs(const std::vector<std::vector<float>>& emb, const std::vector<int>& ids, std::vector<double>* same,
              std::vector<double>* diff) {
  for (size_t a = 0; a < emb.size(); ++a)
    for (size_t b = a + 1; b < emb.size(); ++b) {
      double dot = 0;
      for (size_t k = 0; k < emb[a].size(); ++k) dot += emb[a][k] * emb[b][k];
      (ids[a] == ids[b] ? same : diff)->push_back(1.0 - dot);
    }
}

SeparationStats Separation(std::vector<double> same, std::vector<double> diff) {
  SeparationStats s;
  for (double d : same) s.same += d;
  for (double d : diff) s.different += d;
  s.same_pairs = static_cast<long long>(same.size());
  s.different_pairs = static_cast<long long>(diff.size());
  if (!same.empty()) s.same /= same.size();
  if (!diff.empty()) s.different /= diff.size();
  std::sort(same.begin(), same.end());
  std::sort(diff.begin(), diff.end());
  double wins = 0;
  size_t lo = 0, hi = 0;
  for (double d : same) {
    while (lo < diff.size() && diff[lo] < d) ++lo;
    hi = std::max(hi, lo);
    while (hi < diff.size() && diff[hi] <= d) ++hi;
    wins += (diff.size() - hi) + 0.5 * (hi - lo);
  }
  if (!same.empty() && !diff.empty()) s.auc = wins / (static_cast<double>(same.size()) * diff.size());
  return s;
}

void PrintSeparation(const std::string& name, const SeparationStats& s) {
  std::cout << "  " << name << ": mean cosine distance same-id " << FormatFixed(s.same, 4)
            << " (" << s.same_pairs << " pairs), different-id " << FormatFixed(s.different, 4) << " ("
            << s.different_pairs << " pairs), pair AUC " << FormatFixed(s.auc, 4) << "\n";
}

// pairs are formed within each sequence (one camera), as DeepSORT compares them
void CheckEmbeddings(tracker::ReidNet& net, const std::vector<fs::path>& sequences,
                     const tracker::ReidDatasetConfig& dataset, uint64_t seed) {
  std::vector<double> reid_same, reid_diff, hist_same, hist_diff;
  tracker::ColorHistogramEmbedder histogram{tracker::ColorHistogramConfig{}};
  torch::NoGradGuard no_grad;
  net->eval();
  size_t crops_used = 0, identities = 0;
  for (const fs::path& seq : sequences) {
    std::vector<tracker::ReidSample> samples = tracker::LoadMotReidSamples({seq}, dataset);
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
      const std::vector<cv::Mat> part(crops.begin() + start, crops.begin() + std::min(crops.size(), start + 128));
      const torch::Tensor e = net->forward(tracker::CropImagesToTensor(part)).contiguous();
      const float* p = e.data_ptr<float>();
      for (size_t k = 0; k < part.size(); ++k) reid.emplace_back(p + k * e.size(1), p + (k + 1) * e.size(1));
    }
    for (const cv::Mat& c : crops)
      hist.push_back(histogram.Embed(c, {tracker::Box{0, 0, double(c.cols), double(c.rows)}})[0]);
    AddPairs(reid, ids, &reid_same, &reid_diff);
    AddPairs(hist, ids, &hist_same, &hist_diff);
    crops_used += crops.size();
    identities += std::set<int>(ids.begin(), ids.end()).size();
  }
  if (crops_used == 0) throw InputError("--check: no crops in the check sequences");
  std::cout << "check on " << crops_used << " held-out crops (" << identities << " identity-camera pairs, "
            << sequences.size() << " sequences; pairs within a sequence):\n";
  PrintSeparation("reid_net       ", Separation(reid_same, reid_diff));
  PrintSeparation("color_histogram", Separation(hist_same, hist_diff));
}

void RunTrainReid(const TrainReidArgs& a) {
  tracker::SetComputeThreads(a.threads > 0 ? a.threads : tracker::ComputeThreadsFromEnv());
  tracker::ReidDatasetConfig dataset;
  dataset.frame_stride = a.frame_stride;
  dataset.min_visibility = a.min_visibility;
  dataset.max_samples_per_identity = a.max_per_identity;
  dataset.crop_height = tracker::kReidCropHeight;
  dataset.crop_width = tracker::kReidCropWidth;
  dataset.Validate();

  tracker::ReidNet net{nullptr};
  if (!a.weights.empty()) {
    net = tracker::LoadReidNet(a.weights);
  } else {
    if (a.data.empty()) throw InputError("ldtrack train-reid: give --data DIR (or --weights FILE with --check)");
    if (a.output.empty()) throw InputError("ldtrack train-reid: give -o FILE for the weights");
    const std::vector<fs::path> sequences = SequenceFolders(a.data, "--data");
    const auto load_start = std::chrono::steady_clock::now();
    const std::vector<tracker::ReidSample> samples = tracker::LoadMotReidSamples(sequences, dataset);
    std::set<int> ids;
    for (const auto& s : samples) ids.insert(s.identity);
    std::cout << "loaded " << samples.size() << " crops of " << ids.size() << " identities from "
              << sequences.size() << " sequences in "
              << FormatFixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count(), 1)
              << " s\n";
    tracker::ReidTrainConfig train;
    train.steps = a.steps;
    train.batch_size = a.batch;
    train.learning_rate = a.lr;
    train.seed = a.seed;
    train.output_path = a.output;
    train.show_progress = !a.quiet;
    const auto start = std::chrono::steady_clock::now();
    tracker::ReidTrainResult result = tracker::TrainReidNet(samples, train);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // the mean loss of the last 100 steps is less noisy than the last step's
    const size_t tail = std::min<size_t>(100, result.losses.size());
    double mean_tail = 0;
    for (size_t k = result.losses.size() - tail; k < result.losses.size(); ++k) mean_tail += result.losses[k];
    mean_tail /= tail;
    std::cout << "trained " << train.steps << " steps on " << result.identities << " identities in "
              << FormatFixed(seconds, 1) << " s; loss first " << FormatFixed(result.losses.front(), 4)
              << ", last " << FormatFixed(result.losses.back(), 4) << ", mean of last " << tail << " "
              << FormatFixed(mean_tail, 4) << "; weights " << a.output << " ("
              << fs::file_size(a.output) << " bytes)\n";
    net = result.net;
  }
  if (!a.check.empty()) CheckEmbeddings(net, SequenceFolders(a.check, "--check"), dataset, a.seed);
}

}  // namespace

void RegisterTrainReidCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "train-reid",
      "Train DeepSORT's re-identification CNN (ReidNet) on person crops of sequences written by\n"
      "`ldtrack generate` (one identity per sequence and gt id), and with --check report the mean\n"
      "cosine distance of same-id and different-id pairs of held-out crops.");
  auto a = std::make_shared<TrainReidArgs>();
  cmd->add_option("--data", a->data, "Sequence folders, or folders holding them (repeatable)");
  cmd->add_option("-o,--out", a->output, "Weights file to write (torch::save format)");
  cmd->add_option("--steps", a->steps, "Optimizer steps")->check(CLI::PositiveNumber);
  cmd->add_option("--batch", a->batch, "Crops per step")->check(CLI::Range(2, 4096));
  cmd->add_option("--lr", a->lr, "Adam learning rate")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "Seed of initialisation, sampling and augmentation");
  cmd->add_option("--frame-stride", a->frame_stride, "Use every n-th frame")->check(CLI::PositiveNumber);
  cmd->add_option("--min-visibility", a->min_visibility, "Skip gt rows below this visibility")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--max-per-identity", a->max_per_identity, "Crops kept per identity (0 = all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--check", a->check, "Held-out sequence folders for the separation check (repeatable)");
  cmd->add_option("--weights", a->weights, "Check these weights instead of training (with --check)");
  cmd->add_option("--threads", a->threads, "LibTorch threads (default: all cores)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->callback([a]() { RunTrainReid(*a); });
}

}  // namespace ldt::cli
