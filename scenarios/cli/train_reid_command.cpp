// `ldtrack train-reid`: trains DeepSORT's re-identification CNN (ReidNet) on person crops of
// sequences written by `ldtrack generate` (identities from the simulator), and measures how well
// embeddings separate identities on held-out crops (tracker/reid/reid_check.h); this file only
// parses the command line, finds the sequence folders and prints.
#include <ATen/Parallel.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/text.h"
#include "motchallenge/sequence_folders.h"
#include "scenarios/cli/commands.h"
#include "tracker/reid/reid_check.h"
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
std::vector<fs::path> SequenceFolders(const std::vector<std::string>& dirs,
                                      const std::string& option) {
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

void PrintSeparation(const std::string& name, const tracker::SeparationStats& s) {
  std::cout << "  " << name << ": mean cosine distance same-id " << FormatFixed(s.same, 4) << " ("
            << s.same_pairs << " pairs), different-id " << FormatFixed(s.different, 4) << " ("
            << s.different_pairs << " pairs), pair AUC " << FormatFixed(s.auc, 4) << "\n";
}

// --check: the separation of the net's and the colour histogram's embeddings
void CheckEmbeddings(tracker::ReidNet& net, const std::vector<fs::path>& sequences,
                     const tracker::ReidDatasetConfig& dataset, uint64_t seed) {
  const tracker::ReidCheckResult r = tracker::CheckReidEmbeddings(net, sequences, dataset, seed);
  std::cout << "check on " << r.crops << " held-out crops (" << r.identity_cameras
            << " identity-camera pairs, " << r.sequences
            << " sequences; pairs within a sequence):\n";
  PrintSeparation("reid_net       ", r.reid_net);
  PrintSeparation("color_histogram", r.color_histogram);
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
    if (a.data.empty())
      throw InputError("ldtrack train-reid: give --data DIR (or --weights FILE with --check)");
    if (a.output.empty()) throw InputError("ldtrack train-reid: give -o FILE for the weights");
    const std::vector<fs::path> sequences = SequenceFolders(a.data, "--data");
    const auto load_start = std::chrono::steady_clock::now();
    const std::vector<tracker::ReidSample> samples =
        tracker::LoadMotReidSamples(sequences, dataset);
    std::set<int> ids;
    for (const auto& s : samples) ids.insert(s.identity);
    std::cout
        << "loaded " << samples.size() << " crops of " << ids.size() << " identities from "
        << sequences.size() << " sequences in "
        << FormatFixed(
               std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count(),
               1)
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
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // the mean loss of the last 100 steps is less noisy than the last step's
    const size_t tail = std::min<size_t>(100, result.losses.size());
    double mean_tail = 0;
    for (size_t k = result.losses.size() - tail; k < result.losses.size(); ++k)
      mean_tail += result.losses[k];
    mean_tail /= tail;
    std::cout << "trained " << train.steps << " steps on " << result.identities << " identities in "
              << FormatFixed(seconds, 1) << " s; loss first "
              << FormatFixed(result.losses.front(), 4) << ", last "
              << FormatFixed(result.losses.back(), 4) << ", mean of last " << tail << " "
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
  cmd->add_option("--seed", a->seed, "Seed of initialisation, sampling and augmentation")
      ->check(SeedValue());
  cmd->add_option("--frame-stride", a->frame_stride, "Use every n-th frame")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--min-visibility", a->min_visibility, "Skip gt rows below this visibility")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--max-per-identity", a->max_per_identity, "Crops kept per identity (0 = all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--check", a->check,
                  "Held-out sequence folders for the separation check (repeatable)");
  cmd->add_option("--weights", a->weights,
                  "Check these weights instead of training (with --check)");
  cmd->add_option("--threads", a->threads, "LibTorch threads (default: all cores)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->callback([a]() { RunTrainReid(*a); });
}

}  // namespace ldt::cli
