// `ldtrack run`: track every camera of a scenario (rendered online, or a dataset from `ldtrack
// generate`) with one detector and one or more trackers, and score them (TrackEval layout, report).
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/text.h"
#include "scenarios/cli/commands.h"
#include "scenarios/cli/scenario_args.h"
#include "scenarios/run/run_config.h"
#include "scenarios/run/run_tracking.h"
#include "scenarios/scenario/scenario_loader.h"

namespace ldt::cli {

namespace {

// what the command line fills: RunOptions' fields directly where their types fit, the rest as typed
struct RunArgs {
  ScenarioArgs scenario;
  scenarios::RunOptions run;
  std::string data, config, weights, out;
  bool no_video = false, quiet = false;
};

void AddRunOptions(CLI::App* cmd, RunArgs* a) {
  AddScenarioArgs(cmd, &a->scenario);
  cmd->add_option("--tracker", a->run.trackers,
                  "Trackers (repeatable or comma-separated): sort, deepsort, bytetrack, ldtrack")
      ->delimiter(',')
      ->required();
  cmd->add_option(
      "--detector", a->run.detector,
      "Detections: sim (simulator ground truth + error model), hog, ldtrack, public (each\n"
      "sequence's det/det.txt; needs --data)");
  cmd->add_option(
      "--data", a->data,
      "Instead of rendering: a dataset written by `ldtrack generate`, or any MOTChallenge\n"
      "folder (sequences with seqinfo.ini; img1/, gt/gt.txt, det/det.txt optional: SORT\n"
      "and ByteTrack need no images; a sequence without gt/gt.txt is tracked, not scored)");
  cmd->add_option("--min-score", a->run.min_score,
                  "Drop detections scoring below S (default 0: keep all)");
  cmd->add_option("--benchmark", a->run.benchmark,
                  "Evaluation preprocessing: MOT17 (default; class-8 distractors removed) or MOT15 "
                  "(none; for gt without classes)");
  cmd->add_option("--config", a->config,
                  "Tracker and detector parameters (YAML: sort, deepsort, bytetrack, ldtrack, "
                  "sim_detector, hog sections)");
  cmd->add_option("--ldtrack-weights", a->weights,
                  "LDTrack tracker and detector weights (.pt with its .json; default: the config's "
                  "ldtrack.weights, else the committed ones)");
  cmd->add_option("-o,--out", a->out, "Output folder (refused when not empty, see --force)")
      ->required();
  cmd->add_option("--video-tracker", a->run.video_tracker,
                  "Tracker drawn in the overlay videos (default: the first)");
  cmd->add_flag("--force", a->run.force, "Replace the contents of a non-empty OUT");
  cmd->add_flag("--no-video", a->no_video, "No overlay videos");
  cmd->add_flag("--keep-images", a->run.keep_images,
                "Online: keep the rendered frames in OUT/gt/<seq>/img1");
  cmd->add_flag("--breakdown", a->run.breakdown,
                "Also metrics by visibility, occluder, lighting and pose");
  cmd->add_flag(
      "--save-detections", a->run.save_detections,
      "Write the detector's boxes to OUT/detections/<seq>.txt (frame,k,l,t,w,h,score,-1,-1,-1;\n"
      "`ldtrack eval --res` on them scores detection alone: DetRe, DetPr, DetA)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->add_flag_callback(
         "--print-config",
         [] {
           std::cout << scenarios::RunConfigReference();
           throw CLI::Success();
         },
         "Print every --config section and key with its default, range and meaning (a YAML file "
         "to edit), then exit")
      ->trigger_on_parse();
}

// the options of one run from what the command line gave
scenarios::RunOptions ToRunOptions(const RunArgs& a) {
  scenarios::RunOptions o = a.run;
  o.out = a.out;
  o.video = !a.no_video;
  o.progress = !a.quiet;
  if (!a.config.empty()) o.config = scenarios::LoadRunConfig(a.config);
  if (!a.weights.empty()) o.config.trackers.ldtrack_weights = a.weights;
  if (a.data.empty()) {
    o.scenario = LoadScenarioFromArgs(a.scenario);
    return o;
  }
  if (!a.scenario.scenario.empty())
    throw InputError("give either SCENARIO (render online) or --data DIR, not both");
  o.data = a.data;
  o.max_frames = a.scenario.frames.value_or(0);
  if (a.scenario.frames && (*a.scenario.frames < 1 || *a.scenario.frames > scenarios::kMaxFrames))
    throw InputError("--frames: must be in [1, " + std::to_string(scenarios::kMaxFrames) +
                     "], got " + std::to_string(*a.scenario.frames));
  o.cameras = a.scenario.cameras;
  o.seed = a.scenario.seed;
  return o;
}

void PrintRunSummary(const scenarios::RunSummary& s, const std::string& out) {
  std::cout << "\n" << s.table << "\n";
  for (const std::string& note : s.notes) std::cout << "note: " << note << "\n";
  std::cout << s.sequences.size() << " sequences x " << s.frames << " frames in "
            << FormatFixed(s.total_seconds, 1) << " s (frames " << FormatFixed(s.source_seconds, 1)
            << " s, detector " << FormatFixed(s.detector_seconds, 1) << " s";
  for (const auto& t : s.trackers)
    std::cout << ", " << t.name << " " << FormatFixed(t.seconds, 2) << " s";
  std::cout << ")\n";
  if (!s.video_codec.empty())
    std::cout << "videos: " << out << "/videos (" << s.video_codec << ")\n";
  std::cout << "report: " << s.report_md.string() << "\n";
}

}  // namespace

void RegisterRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run",
      "Track people in every camera of a scenario (rendered online; or a dataset written by\n"
      "`ldtrack generate` with --data) and score the trackers. OUT gets TrackEval's layout:\n"
      "gt/<seq>/, trackers/<tracker>/data/<seq>.txt, report.json, report.md, videos/<seq>.mp4.\n"
      "Several --tracker values run on identical frames and detections.");
  auto args = std::make_shared<RunArgs>();
  AddRunOptions(cmd, args.get());
  cmd->callback(
      [args]() { PrintRunSummary(scenarios::RunTracking(ToRunOptions(*args)), args->out); });
}

}  // namespace ldt::cli
