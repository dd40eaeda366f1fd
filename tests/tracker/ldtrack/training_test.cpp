// The training subsystem: matching of Fig. 3, the loss falling on a tiny fixed batch, divergence
// handling, checkpoints and the MOTChallenge reader.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "tracker/ldtrack/mot_data.h"
#include "tracker/ldtrack/set_loss.h"
#include "tracker/ldtrack/trainer.h"

namespace ldt::tracker::ldtrack {
namespace {
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("ldtrack_test_" + name + "_" + std::to_string(::getpid()));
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
  auto boxes = torch::tensor({0.5f, 0.5f, 0.1f, 0.1f,    // box 0: on gt 12
                              0.21f, 0.2f, 0.1f, 0.2f,   // box 1: on gt 10
                              0.9f, 0.9f, 0.05f, 0.05f,  // box 2: nothing
                              0.2f, 0.2f, 0.1f, 0.2f,    // track (id 11) sits on gt 10's box
                              0.7f, 0.7f, 0.1f, 0.2f})   // false track on gt 11's box
                   .view({5, 4});
  auto logits = torch::zeros({5});
  const std::vector<int> match = MatchQueries(logits, boxes, t, {11, -1}, 3, c);
  EXPECT_EQ(match, (std::vector<int>{2, 0, -1, 1, -1}));
  LossParts loss = SetPredictionLoss(logits, boxes, t, match, c);
  EXPECT_GT(loss.total.item<double>(), 0.0);
  EXPECT_GT(loss.l1, 0.0);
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
    EXPECT_STREQ(e.what(), "network outputs are not finite (NaN or inf); stopping, the last good "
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
  LdTrackConfig other = c;
  other.train.seed = 99;  // different initial weights and generator
  Trainer b(other, torch::kCPU);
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
              std::string::npos) << e.what();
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
  TrainingFrame f = MakeTrainingFrame(cv::Mat(120, 160, CV_8UC3), seqs[0].frames.at(1), c, false, 1.0, 1.0);
  EXPECT_TRUE(torch::allclose(f.targets.boxes,
                              torch::tensor({25.0f / 160, 50.0f / 120, 30.0f / 160, 60.0f / 120}).view({1, 4})));
  TrainingFrame flipped = MakeTrainingFrame(cv::Mat(120, 160, CV_8UC3), seqs[0].frames.at(1), c, true, 1.0, 1.0);
  EXPECT_NEAR(flipped.targets.boxes[0][0].item<float>(), 1.0f - 25.0f / 160, 1e-6);
  // frame 3 is below min_visibility
  EXPECT_TRUE(MakeTrainingFrame(cv::Mat(120, 160, CV_8UC3), seqs[0].frames.at(3), c, false, 1.0, 1.0)
                  .targets.ids.empty());
  try {
    FindMotSequences({dir / "seq-a" / "img1"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no MOTChallenge sequence (SEQ/gt/gt.txt) found"),
              std::string::npos);
  }
  fs::remove_all(dir);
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
  EXPECT_EQ(header, "step,loss,classification,l1,giou,track_queries,seconds");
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

}  // namespace
}  // namespace ldt::tracker::ldtrack
