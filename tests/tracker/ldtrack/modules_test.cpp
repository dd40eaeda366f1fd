// Tensor shapes through every LDTrack module (tiny profile) and config validation messages.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <random>

#include "common/error.h"
#include "tracker/ldtrack/backbone.h"
#include "tracker/ldtrack/config.h"
#include "tracker/ldtrack/itrn.h"
#include "tracker/ldtrack/lfen.h"
#include "tracker/ldtrack/network.h"
#include "tracker/ldtrack/sfen.h"

namespace ldt::tracker::ldtrack {
namespace {

TEST(LdTrackConfig, ProfilesValidateAndUnknownNamesAreRejected) {
  EXPECT_NO_THROW(LdTrackConfig::Profile("small").Validate());
  EXPECT_NO_THROW(LdTrackConfig::Profile("paper").Validate());
  const LdTrackConfig paper = LdTrackConfig::Profile("paper");
  EXPECT_EQ(paper.model.hidden_dim, 288);
  EXPECT_EQ(paper.model.num_boxes, 500);
  EXPECT_EQ(paper.model.encoder_layers, 6);
  try {
    LdTrackConfig::Profile("huge");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "ldtrack profile 'huge': unknown (expected small, paper or tiny)");
  }
  LdTrackConfig c = LdTrackConfig::Profile("small");
  c.tracking.sigma_cls = 1.5;
  try {
    c.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "ldtrack config: tracking.sigma_cls: must be in (0, 1), got 1.5");
  }
}

TEST(LdTrackConfig, JsonRoundTripKeepsTheModel) {
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  c.tracking.n_reid = 9;
  const LdTrackConfig back = ConfigFromJson(ToJson(c));
  EXPECT_EQ(ToJson(back)["model"], ToJson(c)["model"]);
  EXPECT_EQ(back.tracking.n_reid, 9);
}

// (d) the paper flattens the last ResNet-18 block's feature map (Sec. 3.1.1): one level; the
// small profile keeps two (a documented departure)
TEST(LdTrackConfig, PaperProfileHasOneFeatureLevelAndSmallTwo) {
  EXPECT_EQ(LdTrackConfig::Profile("paper").model.feature_levels, 1);
  EXPECT_EQ(LdTrackConfig::Profile("small").model.feature_levels, 2);
  EXPECT_EQ(ToJson(LdTrackConfig::Profile("paper"))["model"]["feature_levels"], 1);
}

// (c) every training option is written and read back
TEST(LdTrackConfig, JsonRecordsEveryTrainingOption) {
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  TrainConfig& t = c.train;
  t.steps = 77;
  t.batch = 2;
  t.lr_backbone = 2e-5;
  t.lr = 3e-4;
  t.lr_drop_step = 50;
  t.lr_drop_factor = 0.2;
  t.weight_decay = 2e-4;
  t.grad_clip = 0.5;
  t.cost_class = 1.5;
  t.cost_l1 = 4.0;
  t.cost_giou = 2.5;
  t.focal_alpha = 0.3;
  t.focal_gamma = 1.5;
  t.aux_loss = false;
  t.min_frame_gap = 2;
  t.max_frame_gap = 4;
  t.track_drop_prob = 0.3;
  t.track_false_prob = 0.2;
  t.track_min_iou = 0.3;
  t.min_visibility = 0.2;
  t.high_noise_fraction = 0.5;
  t.heatmap_weight = 0.7;
  t.quality_weight = 0.5;
  t.extra_positives = 2;
  t.extra_positive_iou = 0.7;
  t.hard_negatives = 6;
  t.brightness_jitter = 0.3;
  t.contrast_jitter = 0.1;
  t.horizontal_flip = false;
  t.crop_prob = 0.25;
  t.crop_min_scale = 0.5;
  t.overlap_weight = 2.5;
  t.overlap_iou = 0.45;
  t.track_box_jitter = 0.15;
  t.log_every = 5;
  t.checkpoint_every = 20;
  t.seed = 12345678901234ull;
  const nlohmann::json j = ToJson(c);
  EXPECT_EQ(j["train"].size(), 37u) << j["train"].dump();
  for (const char* key :
       {"contrast_jitter", "horizontal_flip",  "cost_class",      "cost_l1",
        "cost_giou",       "focal_alpha",      "focal_gamma",     "aux_loss",
        "heatmap_weight",  "quality_weight",   "extra_positives", "extra_positive_iou",
        "hard_negatives",  "crop_prob",        "crop_min_scale",  "overlap_weight",
        "overlap_iou",     "track_box_jitter", "log_every",       "checkpoint_every"}) {
    EXPECT_TRUE(j["train"].contains(key)) << key;
  }
  const LdTrackConfig back = ConfigFromJson(j);
  EXPECT_EQ(ToJson(back), j);
  EXPECT_FALSE(back.train.horizontal_flip);
  EXPECT_DOUBLE_EQ(back.train.contrast_jitter, 0.1);
  EXPECT_DOUBLE_EQ(back.train.heatmap_weight, 0.7);
  EXPECT_DOUBLE_EQ(back.train.quality_weight, 0.5);
  EXPECT_EQ(back.train.extra_positives, 2);
  EXPECT_DOUBLE_EQ(back.train.extra_positive_iou, 0.7);
  EXPECT_EQ(back.train.hard_negatives, 6);
  EXPECT_DOUBLE_EQ(back.train.crop_prob, 0.25);
  EXPECT_DOUBLE_EQ(back.train.crop_min_scale, 0.5);
  EXPECT_DOUBLE_EQ(back.train.overlap_weight, 2.5);
  EXPECT_DOUBLE_EQ(back.train.overlap_iou, 0.45);
  EXPECT_DOUBLE_EQ(back.train.track_box_jitter, 0.15);
  EXPECT_EQ(back.train.seed, 12345678901234ull);
}

// (c) a JSON written before the training options were recorded (or with no train / tracking
// section at all) loads, the missing fields at the profile's defaults
TEST(LdTrackConfig, OlderJsonWithoutTrainingOptionsLoadsWithDefaults) {
  nlohmann::json old = ToJson(LdTrackConfig::Profile("tiny"));
  for (const char* key :
       {"contrast_jitter", "horizontal_flip", "cost_class", "cost_l1", "cost_giou", "focal_alpha",
        "focal_gamma", "aux_loss", "log_every", "checkpoint_every"}) {
    old["train"].erase(key);
  }
  old["train"]["high_noise_fraction"] = 0.5;
  const LdTrackConfig c = ConfigFromJson(old);
  const TrainConfig defaults;
  EXPECT_DOUBLE_EQ(c.train.high_noise_fraction, 0.5);
  EXPECT_DOUBLE_EQ(c.train.contrast_jitter, defaults.contrast_jitter);
  EXPECT_EQ(c.train.horizontal_flip, defaults.horizontal_flip);
  EXPECT_EQ(c.train.aux_loss, defaults.aux_loss);
  EXPECT_DOUBLE_EQ(c.train.cost_l1, defaults.cost_l1);
  EXPECT_EQ(c.train.checkpoint_every, defaults.checkpoint_every);
  nlohmann::json model_only;
  model_only["model"] = old["model"];
  const LdTrackConfig m = ConfigFromJson(model_only);
  EXPECT_EQ(ToJson(m), ToJson(LdTrackConfig::Profile("tiny")));
}

// a tracking key this build does not know (a newer build's option) is refused by name, so weights
// never track silently without an option their JSON sets
TEST(LdTrackModules, ConfigFromJsonRefusesAnUnknownTrackingKey) {
  nlohmann::json j = ToJson(LdTrackConfig::Profile("tiny"));
  j["tracking"]["support_threshold"] = 0.5;
  try {
    ConfigFromJson(j);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tracking.support_threshold: not a tracking option"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("sigma_cls"), std::string::npos) << e.what();
  }
  j["tracking"].erase("support_threshold");
  j["tracking"].erase("zoom_every");  // a missing key keeps its default
  EXPECT_EQ(ConfigFromJson(j).tracking.zoom_every, 1);
}

TEST(LdTrackModules, BackboneReturnsTheLastStagesAtStrides8To32) {
  torch::manual_seed(0);
  ResNet18 net(std::vector<int>{8, 16, 16, 32}, 3);
  auto maps = net(torch::randn({1, 3, 64, 96}));
  ASSERT_EQ(maps.size(), 3u);
  EXPECT_EQ(maps[0].sizes(), (std::vector<int64_t>{1, 16, 8, 12}));
  EXPECT_EQ(maps[1].sizes(), (std::vector<int64_t>{1, 16, 4, 6}));
  EXPECT_EQ(maps[2].sizes(), (std::vector<int64_t>{1, 32, 2, 3}));
}

TEST(LdTrackModules, StemMaxPoolWithoutGradientsEqualsTorchMaxPool) {
  torch::manual_seed(0);
  for (const auto& size : {std::vector<int64_t>{1, 3, 8, 10}, std::vector<int64_t>{2, 4, 7, 9}}) {
    auto x = torch::randn(size) - 1.0;  // negative values: the padding must not win
    const auto expected = torch::max_pool2d(x, 3, 2, 1);
    torch::NoGradGuard no_grad;
    const auto pooled = MaxPool3x3Stride2(x);
    EXPECT_TRUE(pooled.equal(expected)) << "size " << x.sizes();
    EXPECT_TRUE(pooled.is_contiguous()) << "size " << x.sizes();
    const auto channels_last = x.contiguous(torch::MemoryFormat::ChannelsLast);
    const auto pooled_cl = MaxPool3x3Stride2(channels_last);
    EXPECT_TRUE(pooled_cl.equal(expected)) << "size " << x.sizes();
    EXPECT_TRUE(pooled_cl.is_contiguous(torch::MemoryFormat::ChannelsLast));
  }
}

// Eval-mode CPU inference runs the stem channels-last: the same maps as the training path to
// rounding, contiguous. A training-mode pass without gradients (training's previous-frame step)
// keeps the training path's floats exactly.
TEST(LdTrackModules, BackboneInferencePathMatchesTheTrainingPath) {
  torch::manual_seed(0);
  ResNet18 net(std::vector<int>{8, 16, 16, 32}, 3);
  const auto image = torch::randn({1, 64, 96, 3}).permute({0, 3, 1, 2});  // as ImageToInput's
  const auto with_grad = net(image);
  torch::NoGradGuard no_grad;
  const auto train_no_grad = net(image);
  net->eval();
  const auto inference = net(image);
  ASSERT_EQ(inference.size(), 3u);
  for (size_t i = 0; i < inference.size(); ++i) {
    EXPECT_TRUE(train_no_grad[i].equal(with_grad[i].detach())) << "level " << i;
    EXPECT_TRUE(inference[i].is_contiguous()) << "level " << i;
    EXPECT_TRUE(torch::allclose(inference[i], with_grad[i].detach(), 1e-4, 1e-4))
        << "level " << i << ": max difference "
        << (inference[i] - with_grad[i].detach()).abs().max().item<float>();
  }
}

TEST(LdTrackModules, SfenFlattensFeatureMapsIntoTokens) {
  torch::manual_seed(0);
  const ModelConfig c = LdTrackConfig::Profile("tiny").model;  // 64 x 48, levels 2
  Sfen sfen(c);
  Memory m = sfen(torch::randn({1, 3, 48, 64}));
  ASSERT_EQ(m.shapes.size(), 2u);
  EXPECT_EQ(m.shapes[0].height, 3);
  EXPECT_EQ(m.shapes[0].width, 4);
  EXPECT_EQ(m.shapes[1].height, 2);
  EXPECT_EQ(m.shapes[1].width, 2);
  EXPECT_EQ(m.tokens.sizes(), (std::vector<int64_t>{1, 12 + 4, c.hidden_dim}));
  EXPECT_EQ(SinePositionalEncoding(3, 4, 32).sizes(), (std::vector<int64_t>{12, 32}));
}

// SFEN keeps the sine encodings and reference points of the last level shapes: a second image
// size replaces them, and the output equals that of a module that only ever saw that size.
TEST(LdTrackModules, SfenEncodesEachImageSizeAsAFreshModuleWould) {
  torch::manual_seed(0);
  const ModelConfig c = LdTrackConfig::Profile("tiny").model;
  Sfen seen_both(c), fresh(c);
  {
    torch::NoGradGuard no_grad;
    auto from = seen_both->parameters();
    auto to = fresh->parameters();
    for (size_t i = 0; i < from.size(); ++i) to[i].copy_(from[i]);
  }
  const auto small = torch::randn({1, 3, 48, 64}), large = torch::randn({1, 3, 96, 128});
  const Memory first = seen_both(small);
  const Memory second = seen_both(large);
  EXPECT_NE(first.tokens.size(1), second.tokens.size(1));
  EXPECT_TRUE(torch::allclose(second.tokens, fresh(large).tokens));
  EXPECT_TRUE(torch::allclose(seen_both(small).tokens, first.tokens));  // back to the first size
}

TEST(LdTrackModules, FineLevelsBeyondEncodedLevelsAreReadButNotUpdated) {
  torch::manual_seed(0);
  ModelConfig c = LdTrackConfig::Profile("tiny").model;
  c.feature_levels = 3;  // strides 8, 16, 32: 6x8 + 3x4 + 2x2 tokens at 64 x 48
  c.encoded_levels = 2;  // the encoder updates strides 16 and 32 only
  Sfen sfen(c);
  const auto image = torch::randn({1, 3, 48, 64});
  torch::NoGradGuard no_grad;
  Memory before = sfen(image);
  ASSERT_EQ(before.shapes.size(), 3u);
  ASSERT_EQ(before.tokens.size(1), 48 + 12 + 4);
  // change every encoder weight: the stride-8 tokens stay the projected features, the rest move
  for (auto& p : sfen->named_parameters()) {
    if (p.key().rfind("layers.", 0) == 0) p.value().add_(0.1);
  }
  Memory after = sfen(image);
  EXPECT_TRUE(after.tokens.narrow(1, 0, 48).equal(before.tokens.narrow(1, 0, 48)));
  EXPECT_FALSE(torch::allclose(after.tokens.narrow(1, 48, 16), before.tokens.narrow(1, 48, 16)));
  // and the encoder's queries read them: changing the fine level's projection moves the others
  for (auto& p : sfen->named_parameters()) {
    if (p.key().rfind("input_proj0.", 0) == 0) p.value().add_(0.5);
  }
  Memory moved = sfen(image);
  EXPECT_FALSE(torch::allclose(moved.tokens.narrow(1, 48, 16), after.tokens.narrow(1, 48, 16)));
  c.encoded_levels = 4;
  LdTrackConfig bad = LdTrackConfig::Profile("tiny");
  bad.model = c;
  EXPECT_THROW(bad.Validate(), InputError);
}

TEST(LdTrackModules, AFourthLevelAddsStageOneAtStrideFour) {
  torch::manual_seed(0);
  LdTrackConfig config = LdTrackConfig::Profile("tiny");
  config.model.feature_levels = 4;  // strides 4, 8, 16, 32 at 64 x 48
  config.model.encoded_levels = 2;
  config.Validate();
  LdTrackNet net(config.model);
  torch::NoGradGuard no_grad;
  net->eval();
  const Memory memory = net->Encode(torch::randn({1, 3, 48, 64}));
  ASSERT_EQ(memory.shapes.size(), 4u);
  EXPECT_EQ(memory.shapes.front().height, 12);
  EXPECT_EQ(memory.shapes.front().width, 16);
  EXPECT_EQ(memory.tokens.size(1), 192 + 48 + 12 + 4);
  config.model.feature_levels = 5;  // ResNet-18 has four stages
  EXPECT_THROW(config.Validate(), InputError);
}

TEST(LdTrackModules, LfenMapsBoxesToLatents) {
  torch::manual_seed(0);
  Lfen lfen(32);
  EXPECT_EQ(lfen(torch::rand({1, 7, 4})).sizes(), (std::vector<int64_t>{1, 7, 32}));
  EXPECT_EQ(BoxSineEmbedding(torch::rand({5, 4}), 32).sizes(), (std::vector<int64_t>{5, 32}));
}

TEST(LdTrackModules, ItrnOutputsPerLayerLogitsBoxesAndEmbeddings) {
  torch::manual_seed(0);
  const ModelConfig c = LdTrackConfig::Profile("tiny").model;
  Sfen sfen(c);
  Itrn itrn(c);
  Memory m = sfen(torch::randn({1, 3, 48, 64}));
  const int64_t n = 15;
  auto boxes = torch::rand({1, n, 4}) * 0.5 + 0.25;
  DecoderOutput out = itrn(torch::randn({1, n, c.hidden_dim}), boxes, m, torch::tensor({500.0f}));
  ASSERT_EQ(out.logits.size(), static_cast<size_t>(c.decoder_layers));
  EXPECT_EQ(out.logits.back().sizes(), (std::vector<int64_t>{1, n}));
  EXPECT_EQ(out.boxes.back().sizes(), (std::vector<int64_t>{1, n, 4}));
  EXPECT_EQ(out.embeddings.sizes(), (std::vector<int64_t>{1, n, c.hidden_dim}));
  EXPECT_GE(out.boxes.back().min().item<float>(), 0.0f);
  EXPECT_LE(out.boxes.back().max().item<float>(), 1.0f);
}

TEST(LdTrackModules, NetworkInferSplitsBoxAndTrackQueries) {
  torch::manual_seed(0);
  const ModelConfig c = LdTrackConfig::Profile("tiny").model;
  LdTrackNet net(c);
  net->eval();
  TrackQueries tracks;
  tracks.embeddings = torch::randn({1, 3, c.hidden_dim});
  tracks.boxes = torch::full({1, 3, 4}, 0.3f);
  std::mt19937_64 rng(5);
  FramePrediction p = net->Infer(torch::randn({1, 3, 48, 64}), tracks, rng);
  EXPECT_EQ(p.box_scores.sizes(), (std::vector<int64_t>{c.num_boxes}));
  EXPECT_EQ(p.boxes.sizes(), (std::vector<int64_t>{c.num_boxes, 4}));
  EXPECT_EQ(p.box_embeddings.sizes(), (std::vector<int64_t>{c.num_boxes, c.hidden_dim}));
  EXPECT_EQ(p.track_scores.sizes(), (std::vector<int64_t>{3}));
  EXPECT_EQ(p.track_boxes.sizes(), (std::vector<int64_t>{3, 4}));
  EXPECT_EQ(p.track_embeddings.sizes(), (std::vector<int64_t>{3, c.hidden_dim}));
  FramePrediction empty = net->Infer(torch::randn({1, 3, 48, 64}), net->NoTracks(torch::kCPU), rng);
  EXPECT_EQ(empty.track_scores.size(0), 0);
}

TEST(LdTrackModules, InferenceMaySampleMoreBoxesThanTraining) {
  torch::manual_seed(0);
  ModelConfig c = LdTrackConfig::Profile("tiny").model;
  c.inference_boxes = 3 * c.num_boxes;
  LdTrackNet net(c);
  net->eval();
  TrackQueries tracks;
  tracks.embeddings = torch::randn({1, 2, c.hidden_dim});
  tracks.boxes = torch::full({1, 2, 4}, 0.3f);
  std::mt19937_64 rng(5);
  FramePrediction p = net->Infer(torch::randn({1, 3, 48, 64}), tracks, rng);
  EXPECT_EQ(p.boxes.sizes(), (std::vector<int64_t>{3 * c.num_boxes, 4}));
  EXPECT_EQ(p.track_boxes.sizes(), (std::vector<int64_t>{2, 4}));
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
