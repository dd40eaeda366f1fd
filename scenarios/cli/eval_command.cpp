// `ldtrack eval`: scores MOTChallenge results against ground truth with TrackEval's semantics.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/evaluation.h"
#include "metrics/report.h"
#include "scenarios/cli/commands.h"

namespace ldt::cli {
namespace {

struct EvalArgs {
  std::string gt;
  std::string res;
  std::string benchmark = "MOT17";
  std::string tracker;
  std::string json_path;
  std::string csv_path;
  std::string timeline_dir;
  bool breakdown = false;
};

void RunEval(const EvalArgs& args) {
  namespace fs = std::filesystem;
  metrics::EvalOptions options;
  options.benchmark = metrics::ParseBenchmark(args.benchmark);
  options.breakdown = args.breakdown;
  if (!args.timeline_dir.empty() && !args.breakdown)
    throw InputError("--timeline-dir needs --breakdown (timelines are part of the breakdown)");
  std::string tracker_name;
  const auto inputs = metrics::ResolveSequences(args.gt, args.res, args.tracker, &tracker_name);
  const metrics::EvaluationReport report = metrics::Evaluate(inputs, options, tracker_name);

  std::cout << metrics::FormatReportTable(report);
  if (!args.json_path.empty()) {
    WriteFileAtomic(args.json_path, metrics::ReportToJson(report).dump(2) + "\n");
    std::cout << "wrote " << args.json_path << "\n";
  }
  if (!args.csv_path.empty()) {
    WriteFileAtomic(args.csv_path, metrics::ReportToCsv(report));
    std::cout << "wrote " << args.csv_path << "\n";
    if (args.breakdown) {
      fs::path bpath = args.csv_path;
      bpath.replace_filename(bpath.stem().string() + "_breakdown.csv");
      WriteFileAtomic(bpath, metrics::BreakdownToCsv(report));
      std::cout << "wrote " << bpath.string() << "\n";
    }
  }
  if (args.breakdown) {
    // timelines go to --timeline-dir, else beside the JSON or CSV output
    fs::path dir = args.timeline_dir;
    if (dir.empty() && !args.json_path.empty())
      dir = fs::path(args.json_path).parent_path() / "timelines";
    if (dir.empty() && !args.csv_path.empty())
      dir = fs::path(args.csv_path).parent_path() / "timelines";
    if (dir.empty()) {
      std::cout << "timelines not written (give --timeline-dir, --json or --csv)\n";
      return;
    }
    for (const auto& s : report.sequences) {
      const fs::path png = dir / (s.metrics.name + "_timeline.png");
      metrics::WriteTimelinePng(
          png, s.timeline, s.metrics.name + (tracker_name.empty() ? "" : " / " + tracker_name));
      std::cout << "wrote " << png.string() << "\n";
    }
  }
}

}  // namespace

void RegisterEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Score MOTChallenge results against ground truth (TrackEval's CLEAR, Identity, HOTA, Count)");
  cmd->add_option(
         "--gt", args->gt,
         "ground truth: gt.txt, a <seq> folder, or a folder of <seq>/gt/gt.txt (+ seqinfo.ini)")
      ->required();
  cmd->add_option("--res", args->res,
                  "results: <seq>.txt, a folder of <seq>.txt, or trackers/<name>/data/<seq>.txt")
      ->required();
  cmd->add_option("--benchmark", args->benchmark,
                  "MOT17 (default; also MOT16, MOT20): distractor preprocessing; MOT15: none")
      ->check(CLI::IsMember({"MOT15", "MOT16", "MOT17", "MOT20"}));
  cmd->add_option("--tracker", args->tracker, "tracker folder name when the results hold several");
  cmd->add_option("--json", args->json_path,
                  "write metrics as JSON (TrackEval field names, fractions)");
  cmd->add_option("--csv", args->csv_path,
                  "write metrics as CSV (and <stem>_breakdown.csv with --breakdown)");
  cmd->add_flag(
      "--breakdown", args->breakdown,
      "bins by visibility, occluder, lighting, pose (gt/extra.csv) and per-person timeline PNGs");
  cmd->add_option("--timeline-dir", args->timeline_dir,
                  "folder for <seq>_timeline.png (default: timelines/ beside --json or --csv)");
  cmd->callback([args] { RunEval(*args); });
}

}  // namespace ldt::cli
