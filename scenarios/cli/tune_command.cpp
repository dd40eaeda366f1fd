// `ldtrack tune`: evaluate a parameter grid of one tracker on scenarios, with cached inputs.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/text.h"
#include "scenarios/cli/commands.h"
#include "scenarios/scenario/expectation_parse.h"
#include "scenarios/scenario/scenario_loader.h"
#include "scenarios/tune/occlusion_study.h"
#include "scenarios/tune/tune_outputs.h"
#include "scenarios/tune/tune_run.h"

namespace ldt::cli {

namespace {

// what the command line fills
struct TuneArgs {
  std::vector<std::string> files, grids, cameras;
  std::string tracker, metric = "MOTA", detector = "sim", shard = "1/1", tier = "full";
  std::optional<int> frames;
  std::optional<uint64_t> seed;
  std::string out, data, benchmark = "MOT17", weights, study;
  double min_score = 0.0;
  bool no_cache = false, quiet = false;
  std::vector<int> occlusion;
};

void AddTuneOptions(CLI::App* cmd, TuneArgs* a) {
  cmd->add_option("SCENARIO", a->files, "Scenario files (none: the embedded default)");
  cmd->add_option("--tracker", a->tracker, "ldtrack, sort, bytetrack or deepsort")->required();
  cmd->add_option("--grid", a->grids, "NAME=V1,V2,... or NAME=START:STOP:STEP (repeatable)")
      ->required();
  cmd->add_option("--metric", a->metric, "MOTA (default), IDF1 or HOTA: what best.yaml maximises");
  cmd->add_option("--detector", a->detector,
                  "Detections for the baselines: sim (default), hog, ldtrack, public (det/det.txt; "
                  "needs --data)");
  cmd->add_option(
      "--data", a->data,
      "Instead of SCENARIO files: a dataset folder (`ldtrack generate` output or a MOTChallenge\n"
      "folder; every sequence needs gt/gt.txt), e.g. with --detector public");
  cmd->add_option("--min-score", a->min_score,
                  "Drop detections scoring below S (default 0: keep all)");
  cmd->add_option("--benchmark", a->benchmark,
                  "Evaluation preprocessing: MOT17 (default) or MOT15 (none)");
  cmd->add_option("--shard", a->shard, "Evaluate shard K of N (K/N) of the grid points");
  cmd->add_option("--tier", a->tier,
                  "Run the scenarios at a tier (short: their tiers.short), default full");
  cmd->add_option("--frames", a->frames, "Frames per scenario (after the tier)");
  cmd->add_option("--seed", a->seed, "Scenario seed")->check(SeedValue());
  cmd->add_option("--cameras", a->cameras, "Camera subset (comma-separated)")->delimiter(',');
  cmd->add_option("-o,--out", a->out, "Output folder")->required();
  cmd->add_flag("--no-cache", a->no_cache,
                "Render and detect again for every grid point (for timing the cache)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->add_option(
      "--ldtrack-weights", a->weights,
      "LDTrack tracker and detector weights (.pt with its .json; default: the committed ones)");
  cmd->add_option("--study", a->study,
                  "occlusion: the N_reid study on a crossing scenario (see --occlusion)");
  cmd->add_option("--occlusion", a->occlusion,
                  "--study occlusion: full-occlusion lengths in frames (default 5,10,20,40,60)")
      ->delimiter(',');
}

// the tune's options from what the command line gave (scenarios loaded, tier and overrides applied)
scenarios::TuneOptions ToTuneOptions(const TuneArgs& a) {
  scenarios::TuneOptions o;
  std::vector<scenarios::ScenarioSpec> specs;
  if (!a.data.empty()) {
    if (!a.files.empty()) throw InputError("give either SCENARIO files or --data DIR, not both");
    if (a.seed) throw InputError("--seed applies to SCENARIO files, not to --data");
    if (a.frames && (*a.frames < 1 || *a.frames > scenarios::kMaxFrames))
      throw InputError("--frames: must be in [1, " + std::to_string(scenarios::kMaxFrames) +
                       "], got " + std::to_string(*a.frames));
    o.data = a.data;
    o.max_frames = a.frames.value_or(0);
    o.cameras = a.cameras;
  } else if (a.files.empty()) {
    specs.push_back(scenarios::LoadDefaultScenario());
  }
  for (const std::string& f : a.files) specs.push_back(scenarios::LoadScenarioFile(f));
  for (auto& s : specs) {
    s = scenarios::ApplyTier(s, a.tier);
    scenarios::ApplyOverrides(&s, a.frames, a.seed, a.cameras);
  }
  o.scenarios = specs;
  o.tracker = a.tracker;
  o.detector = a.detector;
  o.min_score = a.min_score;
  o.benchmark = a.benchmark;
  for (const std::string& g : a.grids) o.axes.push_back(scenarios::ParseGridArg(g));
  o.metric = a.metric;
  o.shard = scenarios::ParseShard(a.shard, "--shard");
  o.cache = !a.no_cache;
  o.out = a.out;
  o.progress = !a.quiet;
  o.ldtrack_weights = a.weights;
  return o;
}

void RunTuneAndReport(const scenarios::TuneOptions& o, const std::string& out) {
  const scenarios::TuneResult r = scenarios::RunTune(o);
  scenarios::WriteTuneOutputs(r, o.out);
  const size_t n = r.rows.size();
  std::cout << n << " of " << r.grid_size << " grid points (shard " << r.shard << ") in "
            << FormatFixed(r.capture_seconds + r.encode_seconds + r.tracking_seconds, 2)
            << " s: capture " << FormatFixed(r.capture_seconds, 2) << " s, "
            << (r.encode_seconds > 0
                    ? "LDTrack encoder (cached) " + FormatFixed(r.encode_seconds, 2) + " s, "
                    : "")
            << "tracking+evaluation " << FormatFixed(r.tracking_seconds, 2) << " s ("
            << FormatFixed(n ? r.tracking_seconds / static_cast<double>(n) : 0.0, 3)
            << " s per point)\n";
  if (n == r.grid_size && n > 0) {
    const scenarios::TuneRow& b = scenarios::BestRow(r);
    std::cout << "best: point " << b.point << ", " << r.metric << " "
              << FormatFixed(b.metrics.at(r.metric), 4) << " -> "
              << (std::filesystem::path(out) / "best.yaml").string() << "\n";
  }
  std::cout << "table: " << (std::filesystem::path(out) / "tune.md").string() << "\n";
}

}  // namespace

void RegisterTuneCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tune",
      "Evaluate every point of a parameter grid of one tracker on the scenarios (combined), e.g.\n"
      "  ldtrack tune scenarios/suite/focus_crossing_occlusion.yaml --tracker bytetrack \\\n"
      "    --grid track_buffer=5,15,30 --grid match_thresh=0.7:0.9:0.1 -o OUT\n"
      "Frames and detections are computed once per scenario and reused for every point. OUT gets\n"
      "tune.csv, tune.md, best.yaml (for `ldtrack run --config`), heatmap.png, line_<param>.png.");
  auto args = std::make_shared<TuneArgs>();
  AddTuneOptions(cmd, args.get());
  cmd->callback([args]() {
    const scenarios::TuneOptions o = ToTuneOptions(*args);
    if (args->study.empty()) {
      RunTuneAndReport(o, args->out);
      return;
    }
    if (args->study != "occlusion")
      throw InputError("--study " + args->study + ": expected occlusion");
    scenarios::OcclusionStudyOptions so;
    so.tune = o;
    so.occlusion_frames =
        args->occlusion.empty() ? std::vector<int>{5, 10, 20, 40, 60} : args->occlusion;
    std::cout << scenarios::RunOcclusionStudy(so)
              << "\nstudy: " << (std::filesystem::path(args->out) / "study.md").string() << "\n";
  });
}

}  // namespace ldt::cli
