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
#include "tracker/ldtrack/training_run.h"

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
  int feature_levels = 0;
  int num_boxes = 0;
  int decoder_layers = 0;
  int encoded_levels = -1;
  double high_noise = -1.0;
  double heatmap_weight = -1.0;
  double quality_weight = -1.0;
  int extra_positives = -1;
  double extra_positive_iou = -1.0;
  int hard_negatives = -1;
  double focal_alpha = -1.0;
  double crop_prob = -1.0;
  double crop_min_scale = -1.0;
  double overlap_weight = -1.0;
  double overlap_iou = -1.0;
  double track_jitter = -1.0;
  bool reset_inference = false;
  std::optional<int> inference_boxes;
  std::optional<double> sigma_cls, sigma_iou, detect_nms_iou, adopt_iou, reid_iou;
  std::optional<int> n_reid;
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
  if (a.feature_levels > 0) o.config.model.feature_levels = a.feature_levels;
  if (a.num_boxes > 0) o.config.model.num_boxes = a.num_boxes;
  if (a.decoder_layers > 0) o.config.model.decoder_layers = a.decoder_layers;
  if (a.encoded_levels >= 0) o.config.model.encoded_levels = a.encoded_levels;
  if (a.high_noise >= 0.0) o.config.train.high_noise_fraction = a.high_noise;
  if (a.heatmap_weight >= 0.0) o.config.train.heatmap_weight = a.heatmap_weight;
  if (a.quality_weight >= 0.0) o.config.train.quality_weight = a.quality_weight;
  if (a.extra_positives >= 0) o.config.train.extra_positives = a.extra_positives;
  if (a.extra_positive_iou >= 0.0) o.config.train.extra_positive_iou = a.extra_positive_iou;
  if (a.hard_negatives >= 0) o.config.train.hard_negatives = a.hard_negatives;
  if (a.focal_alpha >= 0.0) o.config.train.focal_alpha = a.focal_alpha;
  if (a.crop_prob >= 0.0) o.config.train.crop_prob = a.crop_prob;
  if (a.crop_min_scale >= 0.0) o.config.train.crop_min_scale = a.crop_min_scale;
  if (a.overlap_weight >= 0.0) o.config.train.overlap_weight = a.overlap_weight;
  if (a.track_jitter >= 0.0) o.config.train.track_box_jitter = a.track_jitter;
  if (a.overlap_iou >= 0.0) o.config.train.overlap_iou = a.overlap_iou;
  o.config.Validate();
  for (const std::string& d : a.data) o.data.emplace_back(d);
  o.synthetic = a.synthetic;
  if (!o.synthetic && o.data.empty()) {
    throw InputError("ldtrack train: give --data DIR (or --synthetic for a smoke test)");
  }
  o.output = a.output;
  if (!a.resume.empty()) o.resume = a.resume;
  if (!a.init_from.empty()) o.init_from = a.init_from;
  o.keep_inference_settings = !a.reset_inference;
  o.inference_boxes = a.inference_boxes;
  o.inference_overrides.sigma_cls = a.sigma_cls;
  o.inference_overrides.sigma_iou = a.sigma_iou;
  o.inference_overrides.detect_nms_iou = a.detect_nms_iou;
  o.inference_overrides.n_reid = a.n_reid;
  o.inference_overrides.adopt_iou = a.adopt_iou;
  o.inference_overrides.reid_iou = a.reid_iou;
  o.threads = a.threads;
  o.quiet = a.quiet;
  try {
    const TrainRunResult result = RunTraining(o);
    std::cout << "trained " << o.config.train.steps << " steps, final loss " << result.final_loss
              << ", weights " << o.output.string() << "\n"
              << result.written << "\n";
  } catch (const TrainingDiverged& e) {
    throw InputError(std::string("ldtrack train: training diverged at ") + e.what());
  }
}

// the recipe's model and training options beyond the learning rates
void AddRecipeOptions(CLI::App* cmd, TrainArgs* args) {
  cmd->add_option("--feature-levels", args->feature_levels,
                  "ResNet levels fed to the encoder, 1-4, counted from the last (default: the "
                  "profile's; small 2 = strides 16, 32; 3 adds stride 8, 4 stride 4). With "
                  "--init-from a model with fewer levels, its levels are kept and the finer "
                  "ones are added")
      ->check(CLI::Range(1, 4));
  cmd->add_option("--encoded-levels", args->encoded_levels,
                  "levels the encoder updates, from the coarsest (default 0 = all); e.g. "
                  "--feature-levels 3 --encoded-levels 2 reads stride 8 without encoding it")
      ->check(CLI::Range(0, 4));
  cmd->add_option("--num-boxes", args->num_boxes,
                  "N_bx in training: noised box queries per frame, ground truth padded to it "
                  "(default: the profile's; small 100). Inference uses model.inference_boxes "
                  "when set; no weight depends on it, so --init-from may change it")
      ->check(CLI::Range(1, 5000));
  cmd->add_option("--decoder-layers", args->decoder_layers,
                  "ITRN decoder layers, each with its class and box head (default: the "
                  "profile's; small 3, paper 6). With --init-from a model with fewer layers, "
                  "each added layer starts as a copy of its last one")
      ->check(CLI::Range(1, 24));
  cmd->add_option("--max-gap", args->max_gap, "largest frame gap between T-1 and T (default 3)");
  cmd->add_option("--track-jitter", args->track_jitter,
                  "track reference jitter: each track query's box at T moved by N(0, J) of its "
                  "sides and its sides scaled by exp(N(0, J)), as a lagging or drifted track's "
                  "(default 0: off)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--high-noise", args->high_noise,
                  "share of pairs with diffusion step from the noisiest 20% (default 0: uniform)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--heatmap-weight", args->heatmap_weight,
                  "weight of the auxiliary person-centre heatmap loss on the finest feature level "
                  "(training only, dropped at inference; default 0: off)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--quality-weight", args->quality_weight,
                  "IoU-aware class targets: a matched query's target is 1 - q + q * IoU(box, "
                  "ground truth), with the quality focal loss (default 0: target 1, the paper's "
                  "focal loss; 1: the target is the IoU)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--extra-positives", args->extra_positives,
                  "one-to-many assignment at T: up to this many more box queries per matched "
                  "person, those overlapping it by IoU >= --extra-positive-iou (default 0: off)")
      ->check(CLI::Range(0, 100));
  cmd->add_option("--extra-positive-iou", args->extra_positive_iou,
                  "IoU an extra positive needs with its person (default 0.6)")
      ->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--hard-negatives", args->hard_negatives,
                  "hard-negative box queries: up to this many padding slots of each noised box set "
                  "hold a box over two people standing close or over part of one (IoU < 0.5 "
                  "with every person), trained as background (default 0: off)")
      ->check(CLI::Range(0, 100));
  cmd->add_option("--focal-alpha", args->focal_alpha,
                  "the class loss's weight of positive queries, 1 - alpha for background ones "
                  "(default 0.25, RetinaNet's; 0.5 weighs both alike)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--crop-prob", args->crop_prob,
                  "zoom-in crop augmentation: this share of the frame pairs is cut to one window "
                  "(the same for both frames, aspect kept) before resizing to the input "
                  "(default 0: off)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--crop-min-scale", args->crop_min_scale,
                  "the crop window's smallest side, as a fraction of the frame's; each window's "
                  "is drawn from [this, 1] (default 0.6)")
      ->check(CLI::Range(0.05, 1.0));
  cmd->add_option("--overlap-weight", args->overlap_weight,
                  "draw frames where two people overlap (IoU >= --overlap-iou) with weight 1 + W, "
                  "other frames with weight 1 (default 0: a sequence by length, then a frame "
                  "uniformly)")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--overlap-iou", args->overlap_iou,
                  "IoU of two people's boxes that makes a frame an overlap frame (default 0.3)")
      ->check(CLI::Range(0.01, 1.0));
}

// the inference and tracking values written into MODEL.json
void AddInferenceSettingOptions(CLI::App* cmd, TrainArgs* args) {
  cmd->add_flag("--reset-inference", args->reset_inference,
                "write the profile's inference/tracking defaults into MODEL.json instead "
                "of keeping the existing ones");
  cmd->add_option("--inference-boxes", args->inference_boxes,
                  "model.inference_boxes to write (N_bx at inference, 0: num_boxes)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--sigma-cls", args->sigma_cls, "tracking.sigma_cls to write");
  cmd->add_option("--sigma-iou", args->sigma_iou, "tracking.sigma_iou to write");
  cmd->add_option("--n-reid", args->n_reid, "tracking.n_reid to write")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--detect-nms-iou", args->detect_nms_iou, "tracking.detect_nms_iou to write");
  cmd->add_option("--adopt-iou", args->adopt_iou,
                  "tracking.adopt_iou to write (track-box association; 0: off)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--reid-iou", args->reid_iou,
                  "tracking.reid_iou to write (re-activation on a box over an inactive track's "
                  "last box; 0: off)")
      ->check(CLI::Range(0.0, 1.0));
}

}  // namespace

void RegisterTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "train LDTrack on MOTChallenge sequences");
  cmd->footer(
      "Profiles: small = 320x240, ResNet-18 widths 32-64-128-256, D 128, N_bx 100, 3+3 layers and\n"
      "two feature levels (strides 16 and 32; a departure from the paper for small people at\n"
      "320x240); paper = the paper's Sec. 5 sizes (640x480, widths 64-128-256-512, D 288, N_bx "
      "500,\n"
      "6+6 layers) and one feature level (the last ResNet-18 block, Sec. 3.1.1).\n"
      "\n"
      "MODEL.json holds the whole config, every training option included. Its inference and\n"
      "tracking settings (model.inference_boxes and the whole tracking section: sigma_cls,\n"
      "sigma_iou, n_reid, detect_nms_iou, adopt_iou, reid_iou, ...), which are tuned after\n"
      "training, are kept from the first of: an existing\n"
      "MODEL.json, the JSON beside --init-from's weights, the JSON beside --resume's checkpoint\n"
      "(same profile only); --reset-inference writes the profile's defaults instead, and\n"
      "--inference-boxes, --sigma-cls, --sigma-iou, --n-reid, --detect-nms-iou, --adopt-iou,\n"
      "--reid-iou set single values.\n"
      "The line 'wrote MODEL.json: ...' says what was written.\n"
      "\n"
      "--resume continues a checkpoint with the same model and training options. Only these may\n"
      "change on resume: --steps, --lr, --lr-backbone, --lr-drop (e.g. a learning-rate drop:\n"
      "--resume CKPT --lr-drop 17600 --steps 23000), --high-noise (a noise curriculum switch),\n"
      "--log-every and --checkpoint-every. Any other difference (--batch, --seed, --max-gap, ...)\n"
      "is refused, naming each option\n"
      "with its old and new value; to change those, start a new run with --init-from.");
  cmd->add_option("--data", args->data, "sequence folder or folder of sequences (repeatable)");
  cmd->add_flag("--synthetic", args->synthetic, "train on synthetic rectangles (smoke test)");
  cmd->add_option("--profile", args->profile,
                  "network profile: small (two feature levels) or paper (one feature level, as in "
                  "the paper); see below")
      ->check(CLI::IsMember({"small", "paper", "tiny"}));
  cmd->add_option("-o,--output", args->output,
                  "weights file to write (MODEL.pt; MODEL.json beside)")
      ->required();
  cmd->add_option("--steps", args->steps,
                  "optimiser steps (default: the profile's; may change on --resume)");
  auto* resume =
      cmd->add_option("--resume", args->resume,
                      "checkpoint to resume (MODEL.ckpt); the training options must match "
                      "it except those listed below");
  cmd->add_option(
         "--init-from", args->init_from,
         "warm start from weights of another config (tensors with matching name and shape)")
      ->excludes(resume);
  cmd->add_option("--threads", args->threads, "CPU threads (default: all cores)");
  cmd->add_option("--batch", args->batch, "frame pairs per step (gradient accumulation)");
  cmd->add_option("--seed", args->seed, "seed of weights, sampling and noise")->check(SeedValue());
  cmd->add_option("--log-every", args->log_every,
                  "steps between loss CSV / plot rows (may change on --resume)");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "steps between checkpoints (may change on --resume)");
  cmd->add_option("--lr", args->lr,
                  "transformer learning rate (default 1e-4; may change on --resume)");
  cmd->add_option("--lr-backbone", args->lr_backbone,
                  "ResNet learning rate (default 1e-5; may change on --resume)");
  cmd->add_option("--lr-drop", args->lr_drop,
                  "step after which both learning rates are x0.1 (default 0: never); applies on "
                  "--resume too and may differ from the checkpoint's")
      ->check(CLI::NonNegativeNumber);
  AddRecipeOptions(cmd, args.get());
  AddInferenceSettingOptions(cmd, args.get());
  cmd->add_flag("--quiet", args->quiet, "no progress output");
  cmd->callback([args]() { RunTrain(*args); });
}

}  // namespace ldt::cli
