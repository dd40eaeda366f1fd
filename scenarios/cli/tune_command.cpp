// `ldtrack tune`: evaluate a parameter grid of one tracker on scenarios, with cached inputs.
#include <iostream>
#include <memory>

#include "common/error.h"
#include "common/text.h"
#include "scenarios/cli/commands.h"
#include "scenarios/regress/expectation_parse.h"
#include "scenarios/scenario/scenario_loader.h"
#include "scenarios/tune/occlusion_study.h"
#include "scenarios/tune/tune_outputs.h"
#include "scenarios/tune/tune_run.h"

namespace ldt::cli {

void RegisterTuneCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tune",
      "Evaluate every point of a parameter grid of one tracker on the scenarios (combined), e.g.\n"
      "  ldtrack tune scenarios/suite/focus_crossing_occlusion.yaml --tracker bytetrack \\\n"
      "    --grid track_buffer=5,15,30 --grid match_thresh=0.7:0.9:0.1 -o OUT\n"
      "Frames and detections are computed once per scenario and reused for every point. OUT gets\n"
      "tune.csv, tune.md, best.yaml (for `ldtrack run --config`), heatmap.png, line_<param>.png.");
  auto files = std::make_shared<std::vector<std::string>>();
  auto tracker = std::make_shared<std::string>();
  auto grids = std::make_shared<std::vector<std::string>>();
  auto metric = std::make_shared<std::string>("MOTA");
  auto detector = std::make_shared<std::string>("sim");
  auto shard = std::make_shared<std::string>("1/1");
  auto tier = std::make_shared<std::string>("full");
  auto frames = std::make_shared<std::optional<int>>();
  auto seed = std::make_shared<std::optional<uint64_t>>();
  auto cameras = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto no_cache = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("SCENARIO", *files, "Scenario files (none: the embedded default)");
  cmd->add_option("--tracker", *tracker, "ldtrack, sort, bytetrack or deepsort")->required();
  cmd->add_option("--grid", *grids, "NAME=V1,V2,... or NAME=START:STOP:STEP (repeatable)")->required();
  cmd->add_option("--metric", *metric, "MOTA (default), IDF1 or HOTA: what best.yaml maximises");
  cmd->add_option("--detector", *detector,
                  "Detections for the baselines: sim (default), hog, ldtrack, public (det/det.txt; needs --data)");
  auto data = std::make_shared<std::string>();
  auto min_score = std::make_shared<double>(0.0);
  auto benchmark = std::make_shared<std::string>("MOT17");
  cmd->add_option("--data", *data,
                  "Instead of SCENARIO files: a dataset folder (`ldtrack generate` output or a MOTChallenge\n"
                  "folder; every sequence needs gt/gt.txt), e.g. with --detector public");
  cmd->add_option("--min-score", *min_score, "Drop detections scoring below S (default 0: keep all)");
  cmd->add_option("--benchmark", *benchmark, "Evaluation preprocessing: MOT17 (default) or MOT15 (none)");
  cmd->add_option("--shard", *shard, "Evaluate shard K of N (K/N) of the grid points");
  cmd->add_option("--tier", *tier, "Run the scenarios at a tier (short: their tiers.short), default full");
  cmd->add_option("--frames", *frames, "Frames per scenario (after the tier)");
  cmd->add_option("--seed", *seed, "Scenario seed");
  cmd->add_option("--cameras", *cameras, "Camera subset (comma-separated)")->delimiter(',');
  cmd->add_option("-o,--out", *out, "Output folder")->required();
  cmd->add_flag("--no-cache", *no_cache, "Render and detect again for every grid point (for timing the cache)");
  cmd->add_flag("-q,--quiet", *quiet, "No progress bar");
  auto weights = std::make_shared<std::string>();
  cmd->add_option("--ldtrack-weights", *weights, "LDTrack tracker and detector weights (.pt with its .json; default: the committed ones)");
  auto study = std::make_shared<std::string>();
  auto occlusion = std::make_shared<std::vector<int>>();
  cmd->add_option("--study", *study, "occlusion: the N_reid study on a crossing scenario (see --occlusion)");
  cmd->add_option("--occlusion", *occlusion, "--study occlusion: full-occlusion lengths in frames (default 5,10,20,40,60)")
      ->delimiter(',');
  cmd->callback([=]() {
    scenarios::TuneOptions o;
    std::vector<scenarios::ScenarioSpec> specs;
    if (!data->empty()) {
      if (!files->empty()) throw InputError("give either SCENARIO files or --data DIR, not both");
      if (*seed) throw InputError("--seed applies to SCENARIO files, not to --data");
      if (*frames && **frames < 1) throw InputError("--frames must be >= 1");
      o.data = *data;
      o.max_frames = frames->value_or(0);
      o.cameras = *cameras;
    } else if (files->empty()) {
      specs.push_back(scenarios::LoadDefaultScenario());
    }
    for (const std::string& f : *files) specs.push_back(scenarios::LoadScenarioFile(f));
    for (auto& s : specs) {
      s = scenarios::ApplyTier(s, *tier);
      scenarios::ApplyOverrides(&s, *frames, *seed, *cameras);
    }
    o.scenarios = specs;
    o.tracker = *tracker;
    o.detector = *detector;
    o.min_score = *min_score;
    o.benchmark = *benchmark;
    for (const std::string& g : *grids) o.axes.push_back(scenarios::ParseGridArg(g));
    o.metric = *metric;
    o.shard = scenarios::ParseShard(*shard, "--shard");
    o.cache = !*no_cache;
    o.out = *out;
    o.progress = !*quiet;
    o.ldtrack_weights = *weights;
    if (!study->empty()) {
      if (*study != "occlusion") throw InputError("--study " + *study + ": expected occlusion");
      scenarios::OcclusionStudyOptions so;
      so.tune = o;
      so.occlusion_frames = occlusion->empty() ? std::vector<int>{5, 10, 20, 40, 60} : *occlusion;
      std::cout << scenarios::RunOcclusionStudy(so) << "\nstudy: " << (std::filesystem::path(*out) / "study.md").string() << "\n";
      return;
    }
    const scenarios::TuneResult r = scenarios::RunTune(o);
    scenarios::WriteTuneOutputs(r, o.out);
    const size_t n = r.rows.size();
    std::cout << n << " of " << r.grid_size << " grid points (shard " << r.shard << ") in "
              << FormatFixed(r.capture_seconds + r.encode_seconds + r.tracking_seconds, 2) << " s: capture "
              << FormatFixed(r.capture_seconds, 2) << " s, "
              << (r.encode_seconds > 0 ? "LDTrack encoder (cached) " + FormatFixed(r.encode_seconds, 2) + " s, " : "")
              << "tracking+evaluation "
              << FormatFixed(r.tracking_seconds, 2) << " s ("
              << FormatFixed(n ? r.tracking_seconds / static_cast<double>(n) : 0.0, 3) << " s per point)\n";
    if (n == r.grid_size && n > 0) {
      const scenarios::TuneRow& b = scenarios::BestRow(r);
      std::cout << "best: point " << b.point << ", " << r.metric << " " << FormatFixed(b.metrics.at(r.metric), 4)
                << " -> " << (std::filesystem::path(*out) / "best.yaml").string() << "\n";
    }
    std::cout << "table: " << (std::filesystem::path(*out) / "tune.md").string() << "\n";
  });
}

}  // namespace ldt::cli
