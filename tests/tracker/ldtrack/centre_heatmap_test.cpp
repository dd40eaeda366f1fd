// The centre-heatmap auxiliary loss: CenterNet's radius and targets, its focal loss, and the
// trainer with the head switched on (loss reported, head restored by a checkpoint, saved weights
// without it).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <random>

#include "common/error.h"
#include "tracker/ldtrack/centre_heatmap.h"
#include "tracker/ldtrack/mot_data.h"
#include "tracker/ldtrack/trainer.h"
#include "tracker/ldtrack/weights.h"

namespace ldt::tracker::ldtrack {
namespace {
namespace fs = std::filesystem;

TEST(CentreHeatmap, RadiusFollowsCenterNet) {
  // CenterNet's gaussian_radius((10, 10), 0.7): min(19.07, 36.73, 2.73) -> 2
  EXPECT_EQ(GaussianRadius(10, 10), 2);
  EXPECT_EQ(GaussianRadius(1, 0.5), 0);  // a person under one cell: a single peak
  EXPECT_GT(GaussianRadius(40, 20), GaussianRadius(10, 5));
}

TEST(CentreHeatmap, TargetPeaksAtEachCentreCellAndTakesTheMaximum) {
  // 40 x 30 cells; one large box centred in cell (10, 5), one small box in cell (30, 20), one
  // empty box (skipped)
  const auto boxes = torch::tensor({10.5f / 40, 5.5f / 30, 10.0f / 40, 10.0f / 30, 30.2f / 40,
                                    20.9f / 30, 1.0f / 40, 2.0f / 30, 0.5f, 0.5f, 0.0f, 0.0f})
                         .view({3, 4});
  const auto t = CentreHeatmapTarget(boxes, 30, 40);
  ASSERT_EQ(t.sizes(), (std::vector<int64_t>{30, 40}));
  EXPECT_FLOAT_EQ(t[5][10].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(t[20][30].item<float>(), 1.0f);
  EXPECT_EQ(t.eq(1.0).sum().item<int64_t>(), 2);  // exactly one peak per non-empty box
  EXPECT_GT(t[5][11].item<float>(), 0.0f);        // radius 2: the neighbours are lit
  EXPECT_LT(t[5][11].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(t[5][13].item<float>(), 0.0f);   // outside the radius
  EXPECT_FLOAT_EQ(t[20][31].item<float>(), 0.0f);  // the small box: radius 0
  EXPECT_FLOAT_EQ(t[15][20].item<float>(), 0.0f);  // the empty box left nothing
}

TEST(CentreHeatmap, FocalLossIsSmallForTheTargetAndLargeForTheOpposite) {
  const auto boxes = torch::tensor({0.5f, 0.5f, 0.3f, 0.3f}).view({1, 4});
  const auto target = CentreHeatmapTarget(boxes, 12, 16);
  const auto peaks = target.ge(1.0).to(torch::kFloat);
  const auto good = peaks * 20.0 - (1 - peaks) * 20.0;
  const auto bad = -good;
  const auto prior = torch::full({12, 16}, -2.19f);
  const double l_good = CentreFocalLoss(good, target).item<double>();
  const double l_prior = CentreFocalLoss(prior, target).item<double>();
  const double l_bad = CentreFocalLoss(bad, target).item<double>();
  EXPECT_LT(l_good, 1e-3);
  EXPECT_GT(l_prior, l_good);
  EXPECT_GT(l_bad, l_prior);
  // no people: only the negative term, normalised by 1
  const auto empty = CentreHeatmapTarget(torch::zeros({0, 4}), 12, 16);
  EXPECT_NEAR(CentreFocalLoss(prior, empty).item<double>(), 12 * 16 * 0.01 * -std::log(0.9), 0.01);
}

TEST(CentreHeatmap, TrainerReportsTheLossKeepsTheHeadInCheckpointsAndNotInWeights) {
  const fs::path dir =
      fs::temp_directory_path() / ("ldtrack_test_heatmap_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  LdTrackConfig c = LdTrackConfig::Profile("tiny");
  c.train.heatmap_weight = 1.0;
  SyntheticPairSource source(c);
  std::mt19937_64 data_rng(5);
  const TrainingPair pair = source.Sample(data_rng);
  Trainer a(c, torch::kCPU);
  const StepLoss first = a.Step({pair});
  EXPECT_GT(first.heatmap, 0.0);
  a.SaveCheckpoint(dir / "a.ckpt", 1);
  Trainer b(c, torch::kCPU);
  b.Step({pair});
  b.Step({pair});
  EXPECT_EQ(b.LoadCheckpoint(dir / "a.ckpt"), 1);
  const StepLoss la = a.Step({pair}), lb = b.Step({pair});
  EXPECT_DOUBLE_EQ(la.heatmap, lb.heatmap);  // the head came back with the checkpoint
  EXPECT_DOUBLE_EQ(la.total, lb.total);
  // the heatmap loss falls on a fixed pair
  double last = la.heatmap;
  for (int i = 0; i < 30; ++i) last = a.Step({pair}).heatmap;
  EXPECT_LT(last, first.heatmap);
  // the saved weights load into a plain network: the head is training only
  SaveWeights(a.Net(), c, dir / "w.pt");
  const LoadedModel loaded = LoadWeights(dir / "w.pt", torch::kCPU);
  for (const auto& item : loaded.net->named_parameters()) {
    EXPECT_EQ(item.key().find("heatmap"), std::string::npos) << item.key();
  }
  // a run without the head is not resumed with it (heatmap_weight is a training option)
  LdTrackConfig off = LdTrackConfig::Profile("tiny");
  Trainer plain(off, torch::kCPU);
  EXPECT_EQ(plain.Step({pair}).heatmap, 0.0);
  EXPECT_THROW(plain.LoadCheckpoint(dir / "a.ckpt"), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
