// The training subsystem: matching of Fig. 3, the loss falling on a tiny fixed batch, divergence
// handling, checkpoints and the MOTChallenge reader.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "tracker/ldtrack/box_ops.h"
#include "tracker/ldtrack/mot_data.h"
#include "tracker/ldtrack/set_loss.h"
#include "tracker/ldtrack/trainer.h"
#include "tracker/ldtrack/training_run.h"
#include "tracker/ldtrack/weights.h"

namespace ldt::tracker::ldtrack {
namespace {
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  fs::path p =
      fs::temp_directory_path() / ("ldtrack_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

TEST(SetLoss, TrackQueriesTakeTheirOwnIdentityAndTheRestIsHungarian) {
  TrainConfig c;
  FrameTargets t;
  t.boxes = torch::tensor({0.2f, 0.2f, 0.1f, 0.2f, 0.7f, 0.7f, 0.1f, 0.2f, 0.5f, 0.5f, 0.1f, 0.1f})
                .view({3, 4});
  t.ids = {10, 11, 12};
  // 3 box queries, 2 track queries (identity 11 and a false track)
  auto boxes = torch::tensor({0.5f,  0.5f, 0.1f,  0.1f,   // box 0: on gt 12
                              0.21f, 0.2f, 0.1f,  0.2f,   // box 1: on gt 10
                              0.9f,  0.9f, 0.05f, 0.05f,  // box 2: nothing
                              0.2f,  0.2f, 0.1f,  0.2f,   // track (id 11) sits on gt 10's box
                              0.7f,  0.7f, 0.1f,  0.2f})  // false track on gt 11's box
                   .view({5, 4});
  auto logits = torch::zeros({5});
  const std::vector<int> match = MatchQueries(logits, boxes, t, {11, -1}, 3, c);
  EXPECT_EQ(match, (std::vector<int>{2, 0, -1, 1, -1}));
  LossParts loss = SetPredictionLoss(logits, boxes, t, match, c);
  EXPECT_GT(loss.total.item<double>(), 0.0);
  EXPECT_GT(loss.l1, 0.0);
}

// the focal loss of the paper's recipe, written out: alpha_t * BCE * (1 - p_t)^gamma / num_gt
double ReferenceFocalLoss(const torch::Tensor& logits, const std::vector<int>& match, double num_gt,
                          const TrainConfig& c) {
  double sum = 0.0;
  for (int64_t q = 0; q < logits.size(0); ++q) {
    const double p = 1.0 / (1.0 + std::exp(-logits[q].item<double>()));
    const bool pos = match[q] >= 0;
    const double p_t = pos ? p : 1.0 - p;
    sum += (pos ? c.focal_alpha : 1.0 - c.focal_alpha) * -std::log(p_t) *
           std::pow(1.0 - p_t, c.focal_gamma);
  }
  return sum / num_gt;
}

TEST(SetLoss, QualityWeightZeroIsTheFocalLossAndOneTargetsTheIou) {
  TrainConfig c;
  FrameTargets t;
  t.boxes = torch::tensor({0.3f, 0.3f, 0.1f, 0.2f, 0.7f, 0.7f, 0.1f, 0.2f}).view({2, 4});
  t.ids = {1, 2};
  auto boxes = torch::tensor({0.3f, 0.3f, 0.1f, 0.2f,     // exactly on gt 0 (IoU 1)
                              0.72f, 0.7f, 0.1f, 0.2f,    // shifted off gt 1 (IoU 2/3)
                              0.1f, 0.9f, 0.05f, 0.05f})  // background
                   .view({3, 4});
  const std::vector<int> match = {0, 1, -1};
  auto logits = torch::tensor({0.5f, 1.5f, -1.0f});
  const LossParts focal = SetPredictionLoss(logits, boxes, t, match, c);
  EXPECT_NEAR(focal.classification, ReferenceFocalLoss(logits, match, 2.0, c), 1e-6);

  c.quality_weight = 1.0;
  const LossParts quality = SetPredictionLoss(logits, boxes, t, match, c);
  // query 1's target is its IoU 2/3: BCE(p, 2/3) * |2/3 - p|^2; the others as before
  const double iou = (0.1 - 0.02) * 0.2 / (2 * 0.1 * 0.2 - (0.1 - 0.02) * 0.2);
  auto term = [&](double logit, double y, double alpha) {
    const double p = 1.0 / (1.0 + std::exp(-logit));
    return alpha * -(y * std::log(p) + (1 - y) * std::log(1 - p)) * std::pow(std::abs(y - p), 2);
  };
  const double expected =
      (term(0.5, 1.0, 0.25) + term(1.5, iou, 0.25) + term(-1.0, 0.0, 0.75)) / 2.0;
  EXPECT_NEAR(quality.classification, expected, 1e-5);
  // the box losses do not depend on the class targets
  EXPECT_DOUBLE_EQ(quality.l1, focal.l1);
  EXPECT_DOUBLE_EQ(quality.giou, focal.giou);
  // a box query scored above its IoU is pushed down under the quality target, up under target 1
  auto l = logits.clone().set_requires_grad(true);
  SetPredictionLoss(l, boxes, t, match, c).total.backward();
  EXPECT_GT(l.grad()[1].item<double>(), 0.0);  // gradient descent lowers the logit
  c.quality_weight = 0.0;
  auto l0 = logits.clone().set_requires_grad(true);
  SetPredictionLoss(l0, boxes, t, match, c).total.backward();
  EXPECT_LT(l0.grad()[1].item<double>(), 0.0);
}

TEST(SetLoss, ExtraPositivesLabelOverlappingBoxQueriesOfBoxMatchedPeopleOnly) {
  TrainConfig c;
  FrameTargets t;
  t.boxes = torch::tensor({0.3f, 0.3f, 0.1f, 0.2f, 0.7f, 0.7f, 0.1f, 0.2f}).view({2, 4});
  t.ids = {1, 2};
  auto boxes = torch::tensor({0.3f,   0.3f,  0.1f, 0.2f,   // 0: Hungarian match of gt 0
                              0.305f, 0.3f,  0.1f, 0.2f,   // 1: IoU ~0.9 with gt 0
                              0.31f,  0.3f,  0.1f, 0.2f,   // 2: IoU ~0.82 with gt 0
                              0.34f,  0.3f,  0.1f, 0.2f,   // 3: IoU ~0.43 with gt 0 (too low)
                              0.7f,   0.71f, 0.1f, 0.2f,   // 4: on gt 1, which a track holds
                              0.7f,   0.7f,  0.1f, 0.2f})  // 5: track query of identity 2
                   .view({6, 4});
  const std::vector<int> one_to_one = {0, -1, -1, -1, -1, 1};
  EXPECT_EQ(AddExtraPositives(boxes, t, one_to_one, 5, c), one_to_one);  // off by default
  c.extra_positives = 1;
  EXPECT_EQ(AddExtraPositives(boxes, t, one_to_one, 5, c),
            (std::vector<int>{0, 0, -1, -1, -1, 1}));  // the best overlap only
  c.extra_positives = 3;
  EXPECT_EQ(AddExtraPositives(boxes, t, one_to_one, 5, c),
            (std::vector<int>{0, 0, 0, -1, -1, 1}));  // IoU >= 0.6 only, track's gt none
  c.extra_positive_iou = 0.4;
  EXPECT_EQ(AddExtraPositives(boxes, t, one_to_one, 5, c), (std::vector<int>{0, 0, 0, 0, -1, 1}));
  // the loss takes every positive: class target 1 and box losses for each
  const LossParts one = SetPredictionLoss(torch::zeros({6}), boxes, t, one_to_one, c);
  const LossParts many = SetPredictionLoss(torch::zeros({6}), boxes, t,
                                           AddExtraPositives(boxes, t, one_to_one, 5, c), c);
  EXPECT_GT(many.l1, one.l1);
}

TEST(Training, LossFallsOverFiftyStepsOnATinyFixedBatch) {
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  c.train.lr = 1e-3;
  c.train.lr_backbone = 1e-3;
  c.train.grad_clip = 1.0;
  c.train.seed = 3;
  Trainer trainer(c, torch::kCPU);
  SyntheticPairSource source(c);
  std::mt19937_64 rng(11);
  const std::vector<TrainingPair> batch{source.Sample(rng), source.Sample(rng)};
  // the noise of the diffusion input changes every step: compare window means
  double first = 0.0, last = 0.0;
  for (int step = 0; step < 50; ++step) {
    const double loss = trainer.Step(batch).total;
    if (step < 5) first += loss / 5;
    if (step >= 45) last += loss / 5;
  }
  EXPECT_LT(last, 0.7 * first) << "first " << first << " last " << last;
}

TEST(Training, HardNegativesTakePaddingSlotsAndTrainFinite) {
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  c.train.seed = 3;
  LdTrackConfig with = c;
  with.train.hard_negatives = 4;
  Trainer off(c, torch::kCPU), on(with, torch::kCPU), again(c, torch::kCPU);
  SyntheticPairSource source(c);
  std::mt19937_64 rng(5);
  const TrainingPair pair = source.Sample(rng);
  ASSERT_LT(pair.current.targets.boxes.size(0), c.model.num_boxes);  // padding slots exist
  const double loss_off = off.Step({pair}).total, loss_on = on.Step({pair}).total;
  EXPECT_TRUE(std::isfinite(loss_on));
  EXPECT_NE(loss_on, loss_off);                          // other box queries
  EXPECT_DOUBLE_EQ(again.Step({pair}).total, loss_off);  // off: the same seed, the same step
}

TEST(Training, NonFiniteLossStopsWithAClearMessage) {
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  Trainer trainer(c, torch::kCPU);
  SyntheticPairSource source(c);
  std::mt19937_64 rng(1);
  const TrainingPair pair = source.Sample(rng);
  {
    torch::NoGradGuard no_grad;
    for (auto& p : trainer.Net()->named_parameters()) {
      if (p.key() == "lfen.fc3.bias") p.value().fill_(std::nanf(""));
    }
  }
  try {
    trainer.Step({pair});
    FAIL() << "expected TrainingDiverged";
  } catch (const TrainingDiverged& e) {
    EXPECT_STREQ(e.what(),
                 "network outputs are not finite (NaN or inf); stopping, the last good "
                 "checkpoint is kept");
  }
}

TEST(Training, CheckpointRestoresModelOptimiserStepAndGenerator) {
  const fs::path dir = TempDir("ckpt");
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  SyntheticPairSource source(c);
  std::mt19937_64 data_rng(5);
  const TrainingPair pair = source.Sample(data_rng);
  Trainer a(c, torch::kCPU);
  a.Step({pair});
  a.SaveCheckpoint(dir / "a.ckpt", 1);
  // other weights, optimiser state and generator (another --seed is refused on resume: it is a
  // training option of the checkpoint)
  Trainer b(c, torch::kCPU);
  b.Step({pair});
  b.Step({pair});
  b.Rng().discard(12345);
  EXPECT_EQ(b.LoadCheckpoint(dir / "a.ckpt"), 1);
  // the next step is identical in both
  const double la = a.Step({pair}).total;
  const double lb = b.Step({pair}).total;
  EXPECT_DOUBLE_EQ(la, lb);
  LdTrackConfig small = LdTrackConfig::Profile("small");
  Trainer s(small, torch::kCPU);
  try {
    s.LoadCheckpoint(dir / "a.ckpt");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint was written for profile 'tiny'"),
              std::string::npos)
        << e.what();
  }
  // the same profile with another model field is refused, naming the field and both values
  LdTrackConfig wider = c;
  wider.model.ffn_dim = c.model.ffn_dim * 2;
  Trainer w(wider, torch::kCPU);
  try {
    w.LoadCheckpoint(dir / "a.ckpt");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string expected = "model.ffn_dim: " + std::to_string(c.model.ffn_dim) + " -> " +
                                 std::to_string(wider.model.ffn_dim);
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    // the profile is the same, so the message is about the config, not the profile
    EXPECT_NE(std::string(e.what()).find("written with another model config"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("for profile"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Training, LearningRatesDropOnceAndOverrideAResumedCheckpoint) {
  const fs::path dir = TempDir("lrdrop");
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  c.train.lr = 2e-4;
  c.train.lr_backbone = 3e-5;
  c.train.lr_drop_step = 10;
  Trainer a(c, torch::kCPU);
  a.SetLearningRatesForStep(10);
  EXPECT_DOUBLE_EQ(a.LearningRates().first, 3e-5);
  EXPECT_DOUBLE_EQ(a.LearningRates().second, 2e-4);
  a.SetLearningRatesForStep(11);
  EXPECT_DOUBLE_EQ(a.LearningRates().first, 3e-6);
  EXPECT_DOUBLE_EQ(a.LearningRates().second, 2e-5);
  a.SaveCheckpoint(dir / "a.ckpt", 11);
  // a resumed run with other rates and no drop uses its own rates, not the checkpoint's
  LdTrackConfig resumed = c;
  resumed.train.lr = 5e-5;
  resumed.train.lr_drop_step = 0;
  Trainer b(resumed, torch::kCPU);
  b.LoadCheckpoint(dir / "a.ckpt");
  b.SetLearningRatesForStep(12);
  EXPECT_DOUBLE_EQ(b.LearningRates().first, 3e-5);
  EXPECT_DOUBLE_EQ(b.LearningRates().second, 5e-5);
  fs::remove_all(dir);
}

TEST(MotData, ReadsGeneratedSequencesAndSamplesPairs) {
  const fs::path dir = TempDir("mot");
  const fs::path seq = dir / "seq-a";
  fs::create_directories(seq / "img1");
  fs::create_directories(seq / "gt");
  for (int f = 1; f <= 4; ++f) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.jpg", f);
    cv::imwrite((seq / "img1" / name).string(), cv::Mat(120, 160, CV_8UC3, cv::Scalar(40, 40, 40)));
  }
  std::ofstream((seq / "seqinfo.ini").string())
      << "[Sequence]\nname=seq-a\nimDir=img1\nframeRate=10\nseqLength=4\nimWidth=160\n"
         "imHeight=120\nimExt=.jpg\n";
  std::ofstream((seq / "gt" / "gt.txt").string())
      << "1,1,10,20,30,60,1,1,1.0\n2,1,12,20,30,60,1,1,0.9\n3,1,14,20,30,60,1,1,0.05\n"
         "4,1,16,20,30,60,1,1,1.0\n4,2,100,20,30,60,1,2,1.0\n4,3,100,20,30,60,0,1,1.0\n";
  const auto seqs = FindMotSequences({dir});
  ASSERT_EQ(seqs.size(), 1u);
  EXPECT_EQ(seqs[0].length, 4);
  EXPECT_EQ(seqs[0].width, 160);
  EXPECT_EQ(seqs[0].frames.at(4).size(), 1u);  // class 2 and conf 0 rows are skipped
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  c.train.horizontal_flip = false;
  MotPairSource source(seqs, c);
  std::mt19937_64 rng(2);
  for (int i = 0; i < 10; ++i) {
    TrainingPair p = source.Sample(rng);
    EXPECT_EQ(p.current.image.sizes(), (std::vector<int64_t>{1, 3, 48, 64}));
    EXPECT_LE(p.previous.targets.ids.size(), 1u);
  }
  // frame 1 box in normalised cxcywh
  TrainingFrame f =
      MakeTrainingFrame(cv::Mat(120, 160, CV_8UC3), seqs[0].frames.at(1), c, false, 1.0, 1.0);
  EXPECT_TRUE(torch::allclose(
      f.targets.boxes,
      torch::tensor({25.0f / 160, 50.0f / 120, 30.0f / 160, 60.0f / 120}).view({1, 4})));
  TrainingFrame flipped =
      MakeTrainingFrame(cv::Mat(120, 160, CV_8UC3), seqs[0].frames.at(1), c, true, 1.0, 1.0);
  EXPECT_NEAR(flipped.targets.boxes[0][0].item<float>(), 1.0f - 25.0f / 160, 1e-6);
  // frame 3 is below min_visibility
  EXPECT_TRUE(
      MakeTrainingFrame(cv::Mat(120, 160, CV_8UC3), seqs[0].frames.at(3), c, false, 1.0, 1.0)
          .targets.ids.empty());
  // a zoom-in crop: the same size of input, boxes inside the unit square, and not the uncropped
  // targets; when crop_prob is 0 the window's scale is never drawn (the old random stream)
  LdTrackConfig cropped = c;
  cropped.train.crop_prob = 1.0;
  cropped.train.crop_min_scale = 0.5;
  MotPairSource crop_source(seqs, cropped), plain_source(seqs, c);
  LdTrackConfig off = c;
  off.train.crop_min_scale = 0.3;
  MotPairSource off_source(seqs, off);
  std::mt19937_64 rng_a(5), rng_b(5), rng_c(5);
  int differ = 0;
  for (int i = 0; i < 10; ++i) {
    TrainingPair a = crop_source.Sample(rng_a), b = plain_source.Sample(rng_b);
    TrainingPair o = off_source.Sample(rng_c);
    EXPECT_EQ(a.current.image.sizes(), b.current.image.sizes());
    EXPECT_TRUE(torch::equal(o.current.image, b.current.image));
    EXPECT_TRUE(torch::equal(o.current.targets.boxes, b.current.targets.boxes));
    if (a.current.targets.boxes.numel() > 0) {
      EXPECT_GE(a.current.targets.boxes.min().item<float>(), 0.0f);
      EXPECT_LE(a.current.targets.boxes.max().item<float>(), 1.0f);
    }
    if (!torch::equal(a.current.targets.boxes, b.current.targets.boxes)) ++differ;
  }
  EXPECT_GT(differ, 0);
  try {
    FindMotSequences({dir / "seq-a" / "img1"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no MOTChallenge sequence (<seq>/gt/gt.txt) found"),
              std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(MotData, HasOverlappingPeopleCountsVisiblePairsAtTheIou) {
  const GtPerson a{1, Box{0, 0, 10, 20}, 1.0}, b{2, Box{5, 0, 10, 20}, 1.0};  // IoU 1/3
  const GtPerson far{3, Box{50, 0, 10, 20}, 1.0}, hidden{4, Box{5, 0, 10, 20}, 0.05};
  EXPECT_TRUE(HasOverlappingPeople({a, far, b}, 0.1, 0.3));
  EXPECT_FALSE(HasOverlappingPeople({a, b}, 0.1, 0.4));
  EXPECT_FALSE(HasOverlappingPeople({a, far}, 0.1, 0.3));
  EXPECT_FALSE(HasOverlappingPeople({a, hidden}, 0.1, 0.3));  // below min_visibility
  EXPECT_FALSE(HasOverlappingPeople({a}, 0.1, 0.3));
}

// frames 1-20 hold one person, frames 21-40 two who overlap: with overlap_weight 3 the frames T
// from 21 on carry 20 x 4 of the weight 19 x 1 + 20 x 4 (frames 2-40), ~81 % of the draws instead
// of ~51 %; at weight 0 the sampler draws exactly what the unweighted one does
TEST(MotData, OverlapWeightDrawsFramesWithOverlappingPeopleMoreOften) {
  const fs::path dir = TempDir("overlap");
  const fs::path seq = dir / "seq-o";
  fs::create_directories(seq / "img1");
  fs::create_directories(seq / "gt");
  std::ofstream gt((seq / "gt" / "gt.txt").string());
  for (int f = 1; f <= 40; ++f) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.jpg", f);
    cv::imwrite((seq / "img1" / name).string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(40, 40, 40)));
    gt << f << ",1,10,10,10,20,1,1,1.0\n";
    if (f > 20) gt << f << ",2,14,10,10,20,1,1,1.0\n";  // IoU 0.43 with person 1
  }
  gt.close();
  std::ofstream((seq / "seqinfo.ini").string())
      << "[Sequence]\nname=seq-o\nimDir=img1\nframeRate=10\nseqLength=40\nimWidth=64\n"
         "imHeight=48\nimExt=.jpg\n";
  const auto seqs = FindMotSequences({dir});
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  auto share_of_pairs = [&](const LdTrackConfig& config, int draws) {
    MotPairSource source(seqs, config);
    std::mt19937_64 rng(11);
    int both = 0;
    for (int i = 0; i < draws; ++i) {
      if (source.Sample(rng).current.targets.ids.size() == 2u) ++both;
    }
    return static_cast<double>(both) / draws;
  };
  LdTrackConfig weighted = c;
  weighted.train.overlap_weight = 3.0;
  EXPECT_EQ(MotPairSource(seqs, weighted).OverlapFrameCount(), 20);
  EXPECT_EQ(MotPairSource(seqs, c).OverlapFrameCount(), 0);
  EXPECT_NEAR(share_of_pairs(weighted, 400), 80.0 / 99.0, 0.07);
  EXPECT_NEAR(share_of_pairs(c, 400), 0.51, 0.08);
  LdTrackConfig strict = weighted;
  strict.train.overlap_iou = 0.5;  // no frame qualifies: every frame has weight 1
  EXPECT_EQ(MotPairSource(seqs, strict).OverlapFrameCount(), 0);
  // weight 0 with another overlap_iou: the unweighted stream, pair for pair
  LdTrackConfig off = c;
  off.train.overlap_iou = 0.9;
  MotPairSource off_source(seqs, off), plain_source(seqs, c);
  std::mt19937_64 rng_a(3), rng_b(3);
  for (int i = 0; i < 10; ++i) {
    TrainingPair a = off_source.Sample(rng_a), b = plain_source.Sample(rng_b);
    EXPECT_TRUE(torch::equal(a.current.image, b.current.image));
    EXPECT_TRUE(torch::equal(a.current.targets.boxes, b.current.targets.boxes));
    EXPECT_TRUE(torch::equal(a.previous.targets.boxes, b.previous.targets.boxes));
  }
  fs::remove_all(dir);
}

TEST(Training, CropToWindowMovesPeopleAndScalesVisibility) {
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar(0, 0, 0));
  img.at<cv::Vec3b>(65, 45) = cv::Vec3b(1, 2, 3);
  const std::vector<GtPerson> people = {
      {1, Box{30, 50, 40, 40}, 1.0}, {2, Box{0, 0, 10, 10}, 1.0}, {3, Box{50, 70, 20, 20}, 0.5}};
  // left 0.25 and top 0.5 of the frame, sides halved: x 40-120, y 60-120
  auto [window, moved] = CropToWindow(img, people, CropWindow{0.25, 0.5, 0.5});
  EXPECT_EQ(window.cols, 80);
  EXPECT_EQ(window.rows, 60);
  EXPECT_EQ(window.at<cv::Vec3b>(5, 5), cv::Vec3b(1, 2, 3));
  ASSERT_EQ(moved.size(), 3u);
  EXPECT_DOUBLE_EQ(moved[0].box.left, -10.0);
  EXPECT_DOUBLE_EQ(moved[0].box.top, -10.0);
  EXPECT_DOUBLE_EQ(moved[0].visibility, 30.0 * 30.0 / (40.0 * 40.0));  // the part inside
  EXPECT_DOUBLE_EQ(moved[1].visibility, 0.0);                          // outside the window
  EXPECT_DOUBLE_EQ(moved[2].visibility, 0.5);                          // wholly inside
  // a window that would reach past the frame is moved inside it: x 80-160, y 60-120
  img.at<cv::Vec3b>(65, 85) = cv::Vec3b(7, 8, 9);
  auto [edge, edge_people] = CropToWindow(img, people, CropWindow{0.9, 0.9, 0.5});
  EXPECT_EQ(edge.cols, 80);
  EXPECT_EQ(edge.rows, 60);
  EXPECT_EQ(edge.at<cv::Vec3b>(5, 5), cv::Vec3b(7, 8, 9));
  EXPECT_DOUBLE_EQ(edge_people[2].box.left, -30.0);
}

TEST(Training, RunTrainingWritesWeightsLogsAndResumes) {
  const fs::path dir = TempDir("run");
  TrainRunOptions o;
  o.synthetic = true;
  o.output = dir / "tiny.pt";
  o.config = LdTrackConfig::Profile("tiny");
  o.config.train.steps = 4;
  o.config.train.log_every = 2;
  o.config.train.checkpoint_every = 2;
  o.threads = 2;
  o.quiet = true;
  RunTraining(o);
  EXPECT_TRUE(fs::exists(dir / "tiny.pt"));
  EXPECT_TRUE(fs::exists(dir / "tiny.json"));
  EXPECT_TRUE(fs::exists(dir / "tiny.ckpt"));
  EXPECT_TRUE(fs::exists(dir / "tiny.loss.png"));
  std::ifstream csv((dir / "tiny.loss.csv").string());
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "step,loss,classification,l1,giou,track_queries,seconds,heatmap");
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, 2);
  o.config.train.steps = 6;
  o.resume = dir / "tiny.ckpt";
  RunTraining(o);
  std::ifstream csv2((dir / "tiny.loss.csv").string());
  rows = 0;
  std::getline(csv2, header);
  while (std::getline(csv2, row)) ++rows;
  EXPECT_EQ(rows, 3);
  fs::remove_all(dir);
}

// (a) false tracks: drawn from every unmatched query, never twice, at track_false_prob per true
// track
TEST(TrackAugmentation, FalseTracksComeFromAllUnmatchedQueriesWithoutRepeatAtTheRate) {
  std::vector<int64_t> unmatched;
  for (int64_t q = 10; q < 100; ++q) unmatched.push_back(q);
  std::mt19937_64 rng(4);
  const int trials = 4000, true_tracks = 10;
  int64_t drawn_total = 0;
  std::set<int64_t> seen;
  for (int t = 0; t < trials; ++t) {
    const std::vector<int64_t> drawn = SampleFalseTracks(true_tracks, unmatched, 0.1, rng);
    drawn_total += static_cast<int64_t>(drawn.size());
    const std::set<int64_t> distinct(drawn.begin(), drawn.end());
    ASSERT_EQ(distinct.size(), drawn.size()) << "a query was drawn twice";
    for (int64_t q : drawn) {
      ASSERT_GE(q, 10);
      ASSERT_LT(q, 100);
    }
    seen.insert(drawn.begin(), drawn.end());
  }
  const double rate = static_cast<double>(drawn_total) / (trials * true_tracks);
  EXPECT_NEAR(rate, 0.1, 0.01);  // standard error 0.0015
  EXPECT_EQ(seen.size(), unmatched.size()) << "every unmatched query can be drawn";
  // more successes than unmatched queries: each is drawn once, then the draws stop
  std::vector<int64_t> few{3, 7, 8};
  std::vector<int64_t> all = SampleFalseTracks(50, few, 1.0, rng);
  std::sort(all.begin(), all.end());
  EXPECT_EQ(all, few);
  EXPECT_TRUE(SampleFalseTracks(5, {}, 1.0, rng).empty());
  EXPECT_TRUE(SampleFalseTracks(0, few, 1.0, rng).empty());
  // deterministic for a generator state
  std::mt19937_64 a(9), b(9);
  EXPECT_EQ(SampleFalseTracks(10, unmatched, 0.5, a), SampleFalseTracks(10, unmatched, 0.5, b));
}

// (a) in the trainer: the padded ground-truth queries come first (all matched), the unmatched
// ones after them, and false tracks must still be drawn from those
TEST(TrackAugmentation, TrainerDrawsFalseTracksFromUnmatchedQueriesAfterTheTrueOnes) {
  LdTrackConfig c = LdTrackConfig::Profile("tiny");  // 12 box queries
  c.train.track_drop_prob = 0.0;
  c.train.track_min_iou = 0.0;
  c.train.track_false_prob = 1.0;
  Trainer trainer(c, torch::kCPU);
  FrameTargets targets;
  targets.boxes =
      torch::tensor({0.2f, 0.3f, 0.1f, 0.2f, 0.5f, 0.5f, 0.1f, 0.2f, 0.7f, 0.4f, 0.1f, 0.2f})
          .view({3, 4});
  targets.ids = {4, 5, 6};
  auto boxes = torch::full({12, 4}, 0.1f);
  boxes.narrow(0, 0, 3).copy_(targets.boxes);
  const std::vector<int> match{0, 1, 2, -1, -1, -1, -1, -1, -1, -1, -1, -1};
  const TrainingTrackQueries q = trainer.SelectTrackQueries(boxes, match, targets);
  ASSERT_EQ(q.rows.size(), 6u);
  EXPECT_EQ(q.ids, (std::vector<int>{4, 5, 6, -1, -1, -1}));
  EXPECT_EQ(std::vector<int64_t>(q.rows.begin(), q.rows.begin() + 3),
            (std::vector<int64_t>{0, 1, 2}));
  const std::set<int64_t> false_rows(q.rows.begin() + 3, q.rows.end());
  EXPECT_EQ(false_rows.size(), 3u);
  for (int64_t r : false_rows) EXPECT_GE(r, 3);
  // at track_false_prob 0.3 the rate is 0.3 per true track
  LdTrackConfig rated = c;
  rated.train.track_false_prob = 0.3;
  Trainer t2(rated, torch::kCPU);
  int false_tracks = 0;
  const int calls = 1000;
  for (int i = 0; i < calls; ++i) {
    for (int id : t2.SelectTrackQueries(boxes, match, targets).ids) false_tracks += id < 0;
  }
  EXPECT_NEAR(false_tracks / (3.0 * calls), 0.3, 0.04);
}

TEST(BoxOps, CxcywhToBoxKeepsNormalisedUnitsUnclipped) {
  const Box b = CxcywhToBox(torch::tensor({0.95f, 0.5f, 0.3f, 0.2f}));
  EXPECT_NEAR(b.left, 0.8, 1e-7);
  EXPECT_NEAR(b.top, 0.4, 1e-7);
  EXPECT_NEAR(b.Right(), 1.1, 1e-7);  // past the image edge: not clipped
  EXPECT_NEAR(b.height, 0.2, 1e-7);
  const Box d = CxcywhToBox(torch::tensor({0.5, 0.5, 0.25, 0.5}, torch::kDouble));
  EXPECT_DOUBLE_EQ(d.left, 0.375);
  EXPECT_DOUBLE_EQ(d.Bottom(), 0.75);
}

// The tiny profile with every matched query kept as a track query (no drop, no IoU floor) and no
// false tracks, so SelectTrackQueries returns exactly the matched rows.
LdTrackConfig KeepEveryMatchedTrack() {
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  c.train.track_drop_prob = 0.0;
  c.train.track_min_iou = 0.0;
  c.train.track_false_prob = 0.0;
  return c;
}

// (e) the reference boxes of training's track queries are clipped to the image as at inference
TEST(TrackAugmentation, TrackReferenceBoxesAreClippedToTheImageAsAtInference) {
  // the shared function: corners clipped to the image, sizes kept >= 1e-4
  const auto clipped = ClipTrackReferenceBoxes(
      torch::tensor({0.95f, 0.5f, 0.3f, 0.2f, 0.02f, -0.01f, 0.1f, 0.1f, 0.5f, 0.5f, 0.2f, 0.4f})
          .view({3, 4}),
      320, 240);
  const auto expected =
      torch::tensor({0.9f, 0.5f, 0.2f, 0.2f, 0.035f, 0.02f, 0.07f, 0.04f, 0.5f, 0.5f, 0.2f, 0.4f})
          .view({3, 4});
  EXPECT_TRUE(torch::allclose(clipped, expected, 0.0, 1e-6)) << clipped;
  // it is inference's path: decoder box -> pixel track box (clipped) -> reference box
  const float raw[4] = {0.95f, 0.5f, 0.3f, 0.2f};
  const Box px = NormalisedBoxToPixels(raw, 640, 480);
  EXPECT_DOUBLE_EQ(px.Right(), 640.0);
  EXPECT_TRUE(
      torch::allclose(TrackReferenceBoxes({px}, 640, 480), expected.narrow(0, 0, 1), 0.0, 1e-6));

  // the trainer: a matched box reaching past the right and bottom edges
  Trainer trainer(KeepEveryMatchedTrack(), torch::kCPU);
  FrameTargets targets;
  targets.boxes = torch::tensor({0.9f, 0.9f, 0.3f, 0.4f}).view({1, 4});
  targets.ids = {2};
  auto boxes = torch::full({12, 4}, 0.1f);
  boxes[0].copy_(torch::tensor({0.95f, 0.9f, 0.3f, 0.4f}));
  std::vector<int> match(12, -1);
  match[0] = 0;
  const TrainingTrackQueries q = trainer.SelectTrackQueries(boxes, match, targets);
  ASSERT_EQ(q.rows, (std::vector<int64_t>{0}));
  ASSERT_EQ(q.boxes.sizes(), (std::vector<int64_t>{1, 4}));
  const auto xyxy = CxcywhToXyxy(q.boxes);
  EXPECT_LE(xyxy.max().item<float>(), 1.0f + 1e-6f) << q.boxes;
  EXPECT_GE(xyxy.min().item<float>(), -1e-6f) << q.boxes;
  EXPECT_TRUE(
      torch::allclose(q.boxes, torch::tensor({0.9f, 0.85f, 0.2f, 0.3f}).view({1, 4}), 0.0, 1e-6))
      << q.boxes;
  EXPECT_TRUE(torch::equal(q.boxes, ClipTrackReferenceBoxes(boxes.narrow(0, 0, 1), 64, 48)));
}

// track_box_jitter: the reference boxes of track queries are moved and rescaled by the drawn
// amounts, relative to each box's own sides; 0 leaves them as they are and draws nothing
TEST(TrackAugmentation, TrackBoxJitterMovesAndScalesReferenceBoxesRelativeToTheirSides) {
  const int n = 4000;
  auto boxes = torch::empty({n, 4});
  for (int i = 0; i < n; ++i) {
    boxes[i].copy_(i % 2 ? torch::tensor({0.5f, 0.5f, 0.1f, 0.3f})
                         : torch::tensor({0.3f, 0.6f, 0.04f, 0.1f}));
  }
  std::mt19937_64 rng(7), untouched(7);
  EXPECT_TRUE(torch::equal(JitterTrackReferenceBoxes(boxes, 0.0, rng), boxes));
  EXPECT_EQ(rng(), untouched());  // nothing drawn at 0
  const auto jittered = JitterTrackReferenceBoxes(boxes, 0.1, rng);
  ASSERT_EQ(jittered.sizes(), boxes.sizes());
  // in units of each box's sides: centre offsets ~ N(0, 0.1), log side ratios ~ N(0, 0.1)
  const auto dx = (jittered.select(1, 0) - boxes.select(1, 0)) / boxes.select(1, 2);
  const auto dy = (jittered.select(1, 1) - boxes.select(1, 1)) / boxes.select(1, 3);
  const auto sw = (jittered.select(1, 2) / boxes.select(1, 2)).log();
  const auto sh = (jittered.select(1, 3) / boxes.select(1, 3)).log();
  for (const auto& d : {dx, dy, sw, sh}) {
    EXPECT_NEAR(d.mean().item<double>(), 0.0, 0.01);
    EXPECT_NEAR(d.std().item<double>(), 0.1, 0.01);
  }
  // the four draws of a row are independent of each other
  EXPECT_LT(std::abs(((dx * sw).mean() / (dx.std() * sw.std())).item<double>()), 0.06);
  // the trainer jitters its track queries' boxes before clipping them
  LdTrackConfig c = KeepEveryMatchedTrack();
  c.train.track_box_jitter = 0.2;
  Trainer trainer(c, torch::kCPU);
  FrameTargets targets;
  targets.boxes = torch::tensor({0.5f, 0.5f, 0.2f, 0.4f}).view({1, 4});
  targets.ids = {3};
  auto out = torch::full({12, 4}, 0.1f);
  out[0].copy_(targets.boxes[0]);
  std::vector<int> match(12, -1);
  match[0] = 0;
  const TrainingTrackQueries q = trainer.SelectTrackQueries(out, match, targets);
  ASSERT_EQ(q.rows, (std::vector<int64_t>{0}));
  EXPECT_FALSE(torch::allclose(q.boxes, targets.boxes, 0.0, 1e-4)) << q.boxes;
  EXPECT_TRUE(torch::allclose(q.boxes, targets.boxes, 0.0, 0.3)) << q.boxes;
}

// (c) a resumed run must use the checkpoint's training options, except the resumable ones
TEST(Training, ResumeRefusesOtherTrainingOptionsNamingEachAndAllowsTheResumableOnes) {
  const fs::path dir = TempDir("resume_opts");
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  Trainer a(c, torch::kCPU);
  a.SaveCheckpoint(dir / "a.ckpt", 3);
  LdTrackConfig other = c;
  other.train.contrast_jitter = 0.3;
  other.train.horizontal_flip = false;
  other.train.aux_loss = false;
  other.train.cost_l1 = 4.0;
  Trainer b(other, torch::kCPU);
  try {
    b.LoadCheckpoint(dir / "a.ckpt");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("checkpoint was trained with other training options"), std::string::npos) << m;
    EXPECT_NE(m.find("train.contrast_jitter: 0.2 -> 0.3"), std::string::npos) << m;
    EXPECT_NE(m.find("train.horizontal_flip: true -> false"), std::string::npos) << m;
    EXPECT_NE(m.find("train.aux_loss: true -> false"), std::string::npos) << m;
    EXPECT_NE(m.find("train.cost_l1: 5.0 -> 4.0"), std::string::npos) << m;
    EXPECT_EQ(m.find("train.steps"), std::string::npos) << m;
  }
  // the card's stage 4: --resume ... --lr-drop 17600 --steps 23000 (and other rates / cadence,
  // and other inference settings) resumes
  LdTrackConfig resumable = c;
  resumable.train.steps = 23000;
  resumable.train.lr_drop_step = 17600;
  resumable.train.lr_drop_factor = 0.5;
  resumable.train.lr = 3e-5;
  resumable.train.lr_backbone = 2e-5;
  resumable.train.log_every = 20;
  resumable.train.checkpoint_every = 100;
  resumable.train.high_noise_fraction = 0.5;  // the card's stage 2 switched it on at a resume
  resumable.model.inference_boxes = 30;
  resumable.tracking.sigma_cls = 0.3;
  Trainer r(resumable, torch::kCPU);
  EXPECT_EQ(r.LoadCheckpoint(dir / "a.ckpt"), 3);
  EXPECT_TRUE(TrainOptionConflicts(c.train, resumable.train).empty());
  fs::remove_all(dir);
}

// (b) training keeps the tuned inference / tracking settings of an existing or warm-start JSON
TEST(Training, RunTrainingKeepsTunedInferenceSettingsAndSaysWhatItWrote) {
  const fs::path dir = TempDir("keep_inference");
  TrainRunOptions o;
  o.synthetic = true;
  o.output = dir / "tiny.pt";
  o.config = LdTrackConfig::Profile("tiny");
  o.config.train.steps = 2;
  o.config.train.log_every = 1;
  o.config.train.checkpoint_every = 2;
  o.threads = 1;
  o.quiet = true;
  TrainRunResult first = RunTraining(o);
  EXPECT_TRUE(first.settings_source.empty());
  EXPECT_EQ(first.written, "wrote " + (dir / "tiny.json").string() +
                               ": inference_boxes 0, sigma_cls 0.4, sigma_iou 0.9, n_reid 5, "
                               "detect_nms_iou 0.5, adopt_iou 0.0, reid_iou 0.0 (profile 'tiny' "
                               "defaults)");
  // tune the settings by hand, as the model card did
  nlohmann::json j = nlohmann::json::parse(ReadFile(dir / "tiny.json"));
  j["model"]["inference_boxes"] = 20;
  j["tracking"] = {{"sigma_cls", 0.3},      {"sigma_iou", 0.45}, {"n_reid", 7},
                   {"detect_nms_iou", 0.6}, {"adopt_iou", 0.5},  {"reid_iou", 0.3}};
  WriteFileAtomic(dir / "tiny.json", j.dump(2));
  auto expect_tuned = [](const fs::path& json) {
    const LdTrackConfig c = ConfigFromJson(nlohmann::json::parse(ReadFile(json)));
    EXPECT_EQ(c.model.inference_boxes, 20) << json;
    EXPECT_DOUBLE_EQ(c.tracking.sigma_cls, 0.3) << json;
    EXPECT_DOUBLE_EQ(c.tracking.sigma_iou, 0.45) << json;
    EXPECT_EQ(c.tracking.n_reid, 7) << json;
    EXPECT_DOUBLE_EQ(c.tracking.detect_nms_iou, 0.6) << json;
    EXPECT_DOUBLE_EQ(c.tracking.adopt_iou, 0.5) << json;
    EXPECT_DOUBLE_EQ(c.tracking.reid_iou, 0.3) << json;
  };
  const std::string tuned =
      "inference_boxes 20, sigma_cls 0.3, sigma_iou 0.45, n_reid 7, detect_nms_iou 0.6, "
      "adopt_iou 0.5, reid_iou 0.3";
  // 1. MODEL.json exists: training again into it keeps them
  TrainRunResult again = RunTraining(o);
  expect_tuned(dir / "tiny.json");
  EXPECT_EQ(again.written, "wrote " + (dir / "tiny.json").string() + ": " + tuned + " (kept from " +
                               (dir / "tiny.json").string() + ")");
  // 2. --resume CKPT into a new file: the JSON beside the checkpoint
  TrainRunOptions resumed = o;
  resumed.output = dir / "resumed.pt";
  resumed.resume = dir / "tiny.ckpt";
  resumed.config.train.steps = 3;
  EXPECT_EQ(RunTraining(resumed).settings_source, (dir / "tiny.json").string());
  expect_tuned(dir / "resumed.json");
  // 3. --init-from W into a new file: W's JSON
  TrainRunOptions warm = o;
  warm.output = dir / "warm.pt";
  warm.init_from = dir / "tiny.pt";
  EXPECT_EQ(RunTraining(warm).settings_source, (dir / "tiny.json").string());
  expect_tuned(dir / "warm.json");
  // 4. the user asks otherwise: single values, or the profile's defaults
  TrainRunOptions one = warm;
  one.inference_overrides.sigma_cls = 0.25;
  one.inference_overrides.reid_iou = 0.2;
  one.inference_boxes = 24;
  const LdTrackConfig c1 = RunTraining(one).config;
  EXPECT_DOUBLE_EQ(c1.tracking.sigma_cls, 0.25);
  EXPECT_EQ(c1.model.inference_boxes, 24);
  EXPECT_DOUBLE_EQ(c1.tracking.sigma_iou, 0.45);
  EXPECT_DOUBLE_EQ(c1.tracking.reid_iou, 0.2);
  EXPECT_DOUBLE_EQ(c1.tracking.adopt_iou, 0.5);
  TrainRunOptions reset = o;
  reset.keep_inference_settings = false;
  const TrainRunResult r = RunTraining(reset);
  EXPECT_EQ(ToJson(r.config)["tracking"], ToJson(LdTrackConfig::Profile("tiny"))["tracking"]);
  EXPECT_EQ(
      ConfigFromJson(nlohmann::json::parse(ReadFile(dir / "tiny.json"))).model.inference_boxes, 0);
  fs::remove_all(dir);
}

TEST(Training, WarmStartAddsAFinerFeatureLevelAndKeepsTheCoarseOnes) {
  const fs::path dir = TempDir("levels");
  LdTrackConfig two = LdTrackConfig::Profile("tiny");  // strides 16 and 32
  torch::manual_seed(3);
  LdTrackNet source(two.model);
  SaveWeights(source, two, dir / "two.pt");
  LdTrackConfig three = two;
  three.model.feature_levels = 3;  // adds stride 8 as the new finest level
  Trainer trainer(three, torch::Device(torch::kCPU));
  const auto [copied, total] = trainer.InitFrom(dir / "two.pt");
  std::map<std::string, torch::Tensor> src, dst;
  for (const auto& item : source->named_parameters()) src[item.key()] = item.value();
  for (const auto& item : trainer.Net()->named_parameters()) dst[item.key()] = item.value();
  // only the new level's input projection (conv and GroupNorm, weight and bias) starts fresh
  EXPECT_EQ(copied, total - 4);
  EXPECT_TRUE(dst["sfen.input_proj1.0.weight"].equal(src["sfen.input_proj0.0.weight"]));
  EXPECT_TRUE(dst["sfen.input_proj2.1.bias"].equal(src["sfen.input_proj1.1.bias"]));
  EXPECT_TRUE(dst["sfen.level_embed"].narrow(0, 1, 2).equal(src["sfen.level_embed"]));
  const int64_t heads = two.model.num_heads, points = two.model.num_points;
  for (const std::string name : {"sfen.layers.0.attention.sampling_offsets.bias",
                                 "itrn.layers.1.cross_attention.sampling_offsets.weight",
                                 "sfen.layers.0.attention.attention_weights.weight"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(dst.count(name) && src.count(name));
    auto d = dst[name].reshape({heads, 3, -1});
    auto s = src[name].reshape({heads, 2, -1});
    EXPECT_TRUE(d.narrow(1, 1, 2).equal(s));
  }
  // the new level's attention logits sit 2 below each head's mean: a small share at the start
  const std::string bias = "sfen.layers.0.attention.attention_weights.bias";
  auto d = dst[bias].view({heads, 3, points});
  auto s = src[bias].view({heads, 2, points});
  EXPECT_TRUE(torch::allclose(d.select(1, 0),
                              s.mean({1, 2}, true).squeeze(1).expand({heads, points}) - 2.0));
  // a 3-level net runs on the warm-started weights
  torch::NoGradGuard no_grad;
  trainer.Net()->eval();
  Memory memory =
      trainer.Net()->Encode(torch::rand({1, 3, three.model.input_height, three.model.input_width}));
  EXPECT_EQ(memory.shapes.size(), 3u);
  fs::remove_all(dir);
}

TEST(Training, WarmStartAddsDecoderLayersAsCopiesOfTheLastOne) {
  const fs::path dir = TempDir("layers");
  LdTrackConfig two = LdTrackConfig::Profile("tiny");
  ASSERT_EQ(two.model.decoder_layers, 2);
  torch::manual_seed(4);
  LdTrackNet source(two.model);
  SaveWeights(source, two, dir / "two.pt");
  LdTrackConfig four = two;
  four.model.decoder_layers = 4;
  Trainer trainer(four, torch::Device(torch::kCPU));
  const auto [copied, total] = trainer.InitFrom(dir / "two.pt");
  EXPECT_EQ(copied, total);
  std::map<std::string, torch::Tensor> src, dst;
  for (const auto& item : source->named_parameters()) src[item.key()] = item.value();
  for (const auto& item : trainer.Net()->named_parameters()) dst[item.key()] = item.value();
  // the source's tensors keep their names; each of the last layer's (layer 1: decoder layer,
  // class head, box head) reappears in added layers 2 and 3
  int checked = 0;
  for (const auto& [name, value] : src) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(dst.count(name));
    EXPECT_TRUE(dst[name].equal(value));
    for (const std::string prefix : {"itrn.layers.", "itrn.class_heads.", "itrn.box_heads."}) {
      if (name.rfind(prefix + "1.", 0) != 0) continue;
      const std::string rest = name.substr(prefix.size() + 1);
      for (const std::string added : {"2", "3"}) {
        ASSERT_TRUE(dst.count(prefix + added + rest));
        EXPECT_TRUE(dst[prefix + added + rest].equal(value));
        ++checked;
      }
    }
  }
  EXPECT_EQ(dst.size(), src.size() + checked);  // every other tensor is one of the source's
  EXPECT_GT(checked, 20);  // both added layers, each with its class and box head
  // fewer layers than the source: the first ones are copied, the source's last one is dropped
  LdTrackConfig one = two;
  one.model.decoder_layers = 1;
  Trainer shallow(one, torch::Device(torch::kCPU));
  const auto [copied_one, total_one] = shallow.InitFrom(dir / "two.pt");
  EXPECT_EQ(copied_one, total_one);
  EXPECT_TRUE(shallow.Net()->named_parameters()["itrn.box_heads.0.4.weight"].equal(
      src["itrn.box_heads.0.4.weight"]));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
