// `ldtrack train`: trains LDTrack on MOTChallenge sequences written by `ldtrack generate`.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "scenarios/cli/commands.h"
#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/trainer.h"

namespace ldt::cli {
namespace {

struct TrainArgs {
  std::vector<std::string> data;
  bool synthetic = false;
  std::string profile = "small";
  std::string output;
  int64_t steps = 0;
  std::string resume;
  std::string init_from;
  int threads = 0;
  int batch = 1;
  uint64_t seed = 1;
  int log_every = 10;
  int checkpoint_every = 200;
  double lr = 0.0;
  double lr_backbone = -1.0;
  int64_t lr_drop = 0;
  int max_gap = 0;
  double high_noise = -1.0;
  bool quiet = false;
};

void RunTrain(const TrainArgs& a) {
  using namespace ldt::tracker::ldtrack;
  TrainRunOptions o;
  o.config = LdTrackConfig::Profile(a.profile);
  if (a.steps > 0) o.config.train.steps = a.steps;
  o.config.train.batch = a.batch;
  o.config.train.seed = a.seed;
  o.config.train.log_every = a.log_every;
  o.config.train.checkpoint_every = a.checkpoint_every;
  if (a.lr > 0.0) o.config.train.lr = a.lr;
  if (a.lr_backbone >= 0.0) o.config.train.lr_backbone = a.lr_backbone;
  o.config.train.lr_drop_step = a.lr_drop;
  if (a.max_gap > 0) o.config.train.max_frame_gap = a.max_gap;
  if (a.high_noise >= 0.0) o.config.train.high_noise_fraction = a.high_noise;
  o.config.Validate();
  for (const std::string& d : a.data) o.data.emplace_back(d);
  o.synthetic = a.synthetic;
  if (!o.synthetic && o.data.empty()) {
    throw InputError("ldtrack train: give --data DIR (or --synthetic for a smoke test)");
  }
  o.output = a.output;
  if (!a.resume.empty()) o.resume = a.resume;
  if (!a.init_from.empty()) o.init_from = a.init_from;
  o.threads = a.threads;
  o.quiet = a.quiet;
  try {
    const double loss = RunTraining(o);
    std::cout << "trained " << o.config.train.steps << " steps, final loss " << loss << ", weights "
              << o.output.string() << "\n";
  } catch (const TrainingDiverged& e) {
    throw InputError(std::string("ldtrack train: training diverged at ") + e.what());
  }
}

}  // namespace

void RegisterTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "train LDTrack on MOTChallenge sequences");
  cmd->add_option("--data", args->data, "sequence folder or folder of sequences (repeatable)");
  cmd->add_flag("--synthetic", args->synthetic, "train on synthetic rectangles (smoke test)");
  cmd->add_option("--profile", args->profile, "network profile: small or paper")
      ->check(CLI::IsMember({"small", "paper", "tiny"}));
  cmd->add_option("-o,--output", args->output, "weights file to write (MODEL.pt; MODEL.json beside)")
      ->required();
  cmd->add_option("--steps", args->steps, "optimiser steps (default: the profile's)");
  auto* resume = cmd->add_option("--resume", args->resume, "checkpoint to resume (MODEL.ckpt)");
  cmd->add_option("--init-from", args->init_from,
                  "warm start from weights of another config (tensors with matching name and shape)")
      ->excludes(resume);
  cmd->add_option("--threads", args->threads, "CPU threads (default: all cores)");
  cmd->add_option("--batch", args->batch, "frame pairs per step (gradient accumulation)");
  cmd->add_option("--seed", args->seed, "seed of weights, sampling and noise");
  cmd->add_option("--log-every", args->log_every, "steps between loss CSV / plot rows");
  cmd->add_option("--checkpoint-every", args->checkpoint_every, "steps between checkpoints");
  cmd->add_option("--lr", args->lr, "transformer learning rate (default 1e-4)");
  cmd->add_option("--lr-backbone", args->lr_backbone, "ResNet learning rate (default 1e-5)");
  cmd->add_option("--lr-drop", args->lr_drop,
                  "step after which both learning rates are x0.1 (default 0: never); applies on "
                  "--resume too")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-gap", args->max_gap, "largest frame gap between T-1 and T (default 3)");
  cmd->add_option("--high-noise", args->high_noise,
                  "share of pairs with diffusion step from the noisiest 20% (default 0: uniform)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--quiet", args->quiet, "no progress output");
  cmd->callback([args]() { RunTrain(*args); });
}

}  // namespace ldt::cli
