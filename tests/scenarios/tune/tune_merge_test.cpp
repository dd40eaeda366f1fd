// `ldtrack tune` on a tiny grid over a tiny scenario (SORT, so it is fast), and `ldtrack merge`
// of its shards: the same CSV rows in the same order, the same table, best.yaml and plots.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "scenarios/regress/regress.h"
#include "scenarios/scenario/scenario_loader.h"
#include "scenarios/tune/merge.h"
#include "scenarios/tune/tune_outputs.h"
#include "scenarios/tune/tune_run.h"
#include "tracker/ldtrack/weights.h"

namespace ldt::scenarios {
namespace {
namespace fs = std::filesystem;

ScenarioSpec Tiny() {
  return ParseScenario(
      "name: tiny_tune\nscene: corridor\nframes: 12\nseed: 5\ncameras: [front]\n"
      "robot:\n  motion: {type: still, pose: [0, 0, 0]}\n"
      "people:\n  - {count: 1, spawn: [3.0, 0.3], behaviour: stand}\n"
      "  - {count: 1, spawn: [2.0, -1.0], waypoints: [[2.0, 1.0]], speed: 1.0}\n"
      "render: {width: 160, height: 120, offsamples: 0, shadows: false}\n",
      "tiny.yaml");
}

TuneOptions Options(const fs::path& out, ShardSpec shard) {
  TuneOptions o;
  o.scenarios = {Tiny()};
  o.tracker = "sort";
  o.axes = {ParseGridArg("max_age=1,5"), ParseGridArg("min_hits=1:3:1")};
  o.metric = "IDF1";
  o.shard = shard;
  o.out = out;
  o.progress = false;
  return o;
}

void RunShard(const fs::path& out, ShardSpec shard) {
  WriteTuneOutputs(RunTune(Options(out, shard)), out);
}

TEST(TuneMergeTest, MergedShardsEqualTheUnshardedRun) {
  const fs::path dir = fs::temp_directory_path() / "ldtrack_tune_merge_test";
  fs::remove_all(dir);
  RunShard(dir / "whole", ShardSpec{1, 1});
  for (int k = 1; k <= 4; ++k) RunShard(dir / ("s" + std::to_string(k)), ShardSpec{k, 4});
  // 6 points over 4 shards: 2, 2, 1, 1 rows
  EXPECT_EQ(ReadTuneOutputs(dir / "s1").rows.size(), 2u);
  EXPECT_EQ(ReadTuneOutputs(dir / "s4").rows.size(), 1u);
  EXPECT_FALSE(fs::exists(dir / "s1" / "best.yaml"));
  const MergeSummary m =
      MergeOutputs({dir / "s3", dir / "s1", dir / "s4", dir / "s2"}, dir / "merged", "");
  EXPECT_EQ(m.kind, "tune");
  EXPECT_EQ(m.items, 6u);
  for (const char* f : {"tune.csv", "tune.md", "best.yaml", "tune.json", "heatmap.png",
                        "line_max_age.png", "line_min_hits.png"})
    EXPECT_EQ(ReadFile(dir / "merged" / f), ReadFile(dir / "whole" / f)) << f;
  // the CSV: header and one row per point in point order
  const std::string csv = ReadFile(dir / "whole" / "tune.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "point,max_age,min_hits,HOTA,MOTA,IDF1,MOTP,IDSW,FP,FN");
  EXPECT_EQ(ReadTuneOutputs(dir / "whole").rows.at(4).values, (std::vector<std::string>{"5", "2"}));
  // best.yaml is a run config
  const RunConfig best = LoadRunConfig(dir / "whole" / "best.yaml");
  const TuneResult whole = ReadTuneOutputs(dir / "whole");
  const TuneRow& b = BestRow(whole);
  EXPECT_EQ(best.trackers.sort.max_age, std::stoi(b.values[0]));
  EXPECT_EQ(best.trackers.sort.min_hits, std::stoi(b.values[1]));

  // a missing shard or a shard given twice is refused with the points named
  try {
    MergeOutputs({dir / "s1", dir / "s2", dir / "s3"}, dir / "bad", "");
    ADD_FAILURE() << "merged an incomplete set";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "shards hold 5 of 6 grid points; missing points: 3");
  }
  try {
    MergeOutputs({dir / "s1", dir / "s1", dir / "s2", dir / "s3", dir / "s4"}, dir / "bad", "");
    ADD_FAILURE() << "merged a duplicate shard";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "grid point 0 appears in two shards");
  }
  // issue 13, case 9: tune outputs written into an earlier tune's folder replace its plots
  ldt::WriteFileAtomic(dir / "s1" / "line_track_buffer.png", "an older tune's plot");
  WriteTuneOutputs(ReadTuneOutputs(dir / "s1"), dir / "s1");
  EXPECT_FALSE(fs::exists(dir / "s1" / "line_track_buffer.png"));
  EXPECT_FALSE(fs::exists(dir / "s1" / "best.yaml"));  // a shard has no best point
  // issue 13, case 11: a shard row with NaN metrics or values off the grid was merged
  const fs::path csv_file = dir / "s4" / "tune.csv";
  const std::string good = ReadFile(csv_file);
  const size_t row = good.find('\n') + 1;  // s4 holds one point (3: max_age 5, min_hits 1)
  const std::vector<std::string> cells = Split(Trim(good.substr(row)), ',');
  ASSERT_EQ(cells.size(), 10u);
  ASSERT_EQ(cells[0], "3");
  const auto with_row = [&](const std::string& line) {
    WriteFileAtomic(csv_file, good.substr(0, row) + line + "\n");
  };
  const auto merge_error = [&]() -> std::string {
    try {
      MergeOutputs({dir / "s1", dir / "s2", dir / "s3", dir / "s4"}, dir / "bad", "");
    } catch (const InputError& e) {
      return e.what();
    }
    return "merged";
  };
  with_row("3,5,1,nan," + Join(std::vector<std::string>(cells.begin() + 4, cells.end()), ","));
  EXPECT_EQ(merge_error(),
            csv_file.string() + ":2: bad HOTA value \"nan\" (a finite number is expected)");
  with_row("3,5,7," + Join(std::vector<std::string>(cells.begin() + 3, cells.end()), ","));
  EXPECT_EQ(merge_error(), csv_file.string() + ":2: the values 5,7 are not grid point 3's (5,1)");
  with_row(Join(cells, ","));
  EXPECT_EQ(merge_error(), "merged");
  fs::remove_all(dir);
}

TEST(TuneMergeTest, CachedAndUncachedRunsAgree) {
  const fs::path dir = fs::temp_directory_path() / "ldtrack_tune_cache_test";
  fs::remove_all(dir);
  TuneOptions o = Options(dir / "cached", ShardSpec{1, 3});
  const TuneResult cached = RunTune(o);
  o.cache = false;
  o.out = dir / "uncached";
  const TuneResult uncached = RunTune(o);
  EXPECT_EQ(TuneCsv(cached), TuneCsv(uncached));
  fs::remove_all(dir);
}

// Every point of `r` reported tracks (FP or matches), so comparing its rows says something.
void ExpectSomeTracks(const TuneResult& r, const std::string& what) {
  for (const TuneRow& row : r.rows)
    EXPECT_GT(row.metrics.at("FP") + row.metrics.at("MOTP"), 0.0)
        << what << ", point " << row.point << ": no tracks at all";
}

// LDTrack: SFEN cached once per frame, decoder + track manager per point == the full network
// per point (a randomly initialised "tiny" network, so no committed weights are needed)
TEST(TuneMergeTest, LdTrackEncoderCacheGivesTheSameResults) {
  const fs::path dir = fs::temp_directory_path() / "ldtrack_tune_ld_cache_test";
  fs::remove_all(dir);
  torch::manual_seed(3);
  tracker::ldtrack::LdTrackConfig config = tracker::ldtrack::LdTrackConfig::Profile("tiny");
  config.tracking.sigma_cls = 0.005;  // an untrained network scores ~0.01; keep tracks alive
  tracker::ldtrack::LdTrackNet net(config.model);
  tracker::ldtrack::SaveWeights(net, config, dir / "tiny.pt");
  TuneOptions o = Options(dir / "cached", ShardSpec{1, 1});
  o.tracker = "ldtrack";
  o.axes = {ParseGridArg("n_reid=0,5"), ParseGridArg("sigma_cls=0.004,0.006")};
  o.ldtrack_weights = dir / "tiny.pt";
  const TuneResult cached = RunTune(o);
  o.cache = false;
  o.out = dir / "uncached";
  const TuneResult uncached = RunTune(o);
  ASSERT_EQ(cached.rows.size(), 4u);
  ExpectSomeTracks(cached, "n_reid x sigma_cls");
  EXPECT_EQ(TuneCsv(cached), TuneCsv(uncached));
  EXPECT_GT(cached.encode_seconds, 0.0);
  fs::remove_all(dir);
}

// the same with tracking.zoom_crop: the crops are encoded once as well, in the frames zoom_every
// zooms (in all of them where the grid varies zoom_every); a grid that sets zoom_crop to one value
// encodes the crop of that value
TEST(TuneMergeTest, LdTrackEncoderCacheWithTheZoomedCropGivesTheSameResults) {
  const fs::path dir = fs::temp_directory_path() / "ldtrack_tune_ld_zoom_cache_test";
  fs::remove_all(dir);
  torch::manual_seed(3);
  tracker::ldtrack::LdTrackConfig config = tracker::ldtrack::LdTrackConfig::Profile("tiny");
  config.tracking.sigma_cls = 0.005;
  config.tracking.zoom_crop = 0.5;
  config.tracking.zoom_every = 2;
  tracker::ldtrack::LdTrackNet net(config.model);
  tracker::ldtrack::SaveWeights(net, config, dir / "tiny.pt");
  for (const std::vector<std::string>& grid :
       {std::vector<std::string>{"n_reid=0,5"}, std::vector<std::string>{"zoom_every=1,2"},
        std::vector<std::string>{"zoom_crop=0.4", "sigma_cls=0.004,0.006"}}) {
    TuneOptions o = Options(dir / "cached", ShardSpec{1, 1});
    o.tracker = "ldtrack";
    o.axes.clear();
    for (const std::string& g : grid) o.axes.push_back(ParseGridArg(g));
    o.ldtrack_weights = dir / "tiny.pt";
    const TuneResult cached = RunTune(o);
    o.cache = false;
    o.out = dir / "uncached";
    const TuneResult uncached = RunTune(o);
    ASSERT_EQ(cached.rows.size(), 2u) << grid[0];
    EXPECT_EQ(TuneCsv(cached), TuneCsv(uncached)) << grid[0];
    EXPECT_GT(cached.encode_seconds, 0.0) << grid[0];
    ExpectSomeTracks(cached, grid[0]);
  }
  fs::remove_all(dir);
}

TEST(TuneMergeTest, LdTrackDetectorUsesTheWeightsGiven) {
  TuneOptions o =
      Options(fs::temp_directory_path() / "ldtrack_tune_ld_detector_test", ShardSpec{1, 1});
  o.detector = "ldtrack";
  o.ldtrack_weights = "/nonexistent/weights.pt";
  try {
    RunTune(o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/weights.pt"), std::string::npos) << e.what();
  }
  fs::remove_all(o.out);
}

TEST(TuneMergeTest, RegressShardsMergeToTheUnshardedVerdicts) {
  RegressResult a, b, whole;
  a.tier = b.tier = whole.tier = "short";
  a.all_items = b.all_items = whole.all_items = {"alpha|s0|sim", "beta|s0|sim"};
  a.shard = "2/2";  // ShardByKey: the sorted items alternate, so 1/2 holds alpha and 2/2 beta
  b.shard = "1/2";
  RegressCase c1, c2, c3;
  c1.scenario = "alpha";
  c1.tracker = "sort";
  c1.detector = "sim";
  c2.scenario = "alpha";
  c2.tracker = "bytetrack";
  c2.detector = "sim";
  c3.scenario = "beta";
  c3.tracker = "sort";
  c3.detector = "sim";
  c3.error = "render failed";
  a.cases = {c3};
  b.cases = {c2, c1};
  whole.cases = {c2, c1, c3};  // sorted by key: alpha|..|bytetrack, alpha|..|sort, beta
  const RegressResult m = MergeRegress({a, b}, {"a", "b"});
  EXPECT_EQ(RegressToJson(m).dump(), RegressToJson(whole).dump());
  EXPECT_EQ(FailureLines(m), (std::vector<std::string>{"FAIL beta sort error: render failed"}));
  const auto message = [](const std::vector<RegressResult>& shards,
                          const std::vector<std::string>& names) {
    try {
      MergeRegress(shards, names);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("merged");
  };
  EXPECT_EQ(message({a, a}, {"a", "a2"}), "a2: shard 2/2 is given twice (also a)");
  // a missing shard fails the merge, naming the shard and the items it held
  EXPECT_EQ(message({a}, {"a"}), "missing regress shards: 1/2 (alpha|s0|sim)");
  RegressResult empty = a;  // an empty shard of a one-item run is complete only with the other
  empty.cases.clear();
  empty.all_items = {"alpha|s0|sim"};
  EXPECT_EQ(message({empty}, {"e"}), "missing regress shards: 1/2 (alpha|s0|sim)");
  RegressResult other = b;
  other.shard = "1/3";
  EXPECT_EQ(message({a, other}, {"a", "o"}), "o: shard 1/3 is not of the same split as a's 2/2");
  other = b;
  other.all_items = {"alpha|s0|sim"};
  EXPECT_EQ(message({a, other}, {"a", "o"}),
            "o: not a shard of the same regress run as a (its work items differ)");
}

}  // namespace
}  // namespace ldt::scenarios
