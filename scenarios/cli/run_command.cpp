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
#include "scenarios/run/run_tracking.h"

namespace ldt::cli {

void RegisterRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run",
      "Track people in every camera of a scenario (rendered online; or a dataset written by\n"
      "`ldtrack generate` with --data) and score the trackers. OUT gets TrackEval's layout:\n"
      "gt/<seq>/, trackers/<tracker>/data/<seq>.txt, report.json, report.md, videos/<seq>.mp4.\n"
      "Several --tracker values run on identical frames and detections.");
  auto args = std::make_shared<ScenarioArgs>();
  auto trackers = std::make_shared<std::vector<std::string>>();
  auto detector = std::make_shared<std::string>("sim");
  auto data = std::make_shared<std::string>();
  auto config = std::make_shared<std::string>();
  auto weights = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto video_tracker = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  auto no_video = std::make_shared<bool>(false);
  auto keep_images = std::make_shared<bool>(false);
  auto breakdown = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  auto min_score = std::make_shared<double>(0.0);
  auto save_detections = std::make_shared<bool>(false);
  auto benchmark = std::make_shared<std::string>("MOT17");
  AddScenarioArgs(cmd, args.get());
  cmd->add_option("--tracker", *trackers, "Trackers (repeatable or comma-separated): sort, deepsort, bytetrack, ldtrack")
      ->delimiter(',')
      ->required();
  cmd->add_option("--detector", *detector,
                  "Detections: sim (simulator ground truth + error model), hog, ldtrack, public (each\n"
                  "sequence's det/det.txt; needs --data)");
  cmd->add_option("--data", *data,
                  "Instead of rendering: a dataset written by `ldtrack generate`, or any MOTChallenge\n"
                  "folder (sequences with seqinfo.ini; img1/, gt/gt.txt, det/det.txt optional: SORT\n"
                  "and ByteTrack need no images; a sequence without gt/gt.txt is tracked, not scored)");
  cmd->add_option("--min-score", *min_score, "Drop detections scoring below S (default 0: keep all)");
  cmd->add_option("--benchmark", *benchmark,
                  "Evaluation preprocessing: MOT17 (default; class-8 distractors removed) or MOT15 "
                  "(none; for gt without classes)");
  cmd->add_option("--config", *config, "Tracker and detector parameters (YAML: sort, deepsort, bytetrack, ldtrack, "
                                       "sim_detector, hog sections)");
  cmd->add_option("--ldtrack-weights", *weights,
                  "LDTrack tracker and detector weights (.pt with its .json; default: the config's "
                  "ldtrack.weights, else the committed ones)");
  cmd->add_option("-o,--out", *out, "Output folder (refused when not empty, see --force)")->required();
  cmd->add_option("--video-tracker", *video_tracker, "Tracker drawn in the overlay videos (default: the first)");
  cmd->add_flag("--force", *force, "Replace the contents of a non-empty OUT");
  cmd->add_flag("--no-video", *no_video, "No overlay videos");
  cmd->add_flag("--keep-images", *keep_images, "Online: keep the rendered frames in OUT/gt/<seq>/img1");
  cmd->add_flag("--breakdown", *breakdown, "Also metrics by visibility, occluder, lighting and pose");
  cmd->add_flag("--save-detections", *save_detections,
                "Write the detector's boxes to OUT/detections/<seq>.txt (frame,k,l,t,w,h,score,-1,-1,-1;\n"
                "`ldtrack eval --res` on them scores detection alone: DetRe, DetPr, DetA)");
  cmd->add_flag("-q,--quiet", *quiet, "No progress bar");
  cmd->callback([=]() {
    scenarios::RunOptions o;
    o.trackers = *trackers;
    o.detector = *detector;
    o.min_score = *min_score;
    o.save_detections = *save_detections;
    o.benchmark = *benchmark;
    o.out = *out;
    o.force = *force;
    o.video = !*no_video;
    o.video_tracker = *video_tracker;
    o.keep_images = *keep_images;
    o.breakdown = *breakdown;
    o.progress = !*quiet;
    if (!config->empty()) o.config = scenarios::LoadRunConfig(*config);
    if (!weights->empty()) o.config.trackers.ldtrack_weights = *weights;
    if (data->empty()) {
      o.scenario = LoadScenarioFromArgs(*args);
    } else {
      if (!args->scenario.empty())
        throw InputError("give either SCENARIO (render online) or --data DIR, not both");
      o.data = *data;
      o.max_frames = args->frames.value_or(0);
      if (args->frames && *args->frames < 1) throw InputError("--frames must be >= 1");
      o.cameras = args->cameras;
      o.seed = args->seed;
    }
    const scenarios::RunSummary s = scenarios::RunTracking(o);
    std::cout << "\n" << s.table << "\n";
    for (const std::string& note : s.notes) std::cout << "note: " << note << "\n";
    std::cout << s.sequences.size() << " sequences x " << s.frames << " frames in " << FormatFixed(s.total_seconds, 1)
              << " s (frames " << FormatFixed(s.source_seconds, 1) << " s, detector "
              << FormatFixed(s.detector_seconds, 1) << " s";
    for (const auto& t : s.trackers) std::cout << ", " << t.name << " " << FormatFixed(t.seconds, 2) << " s";
    std::cout << ")\n";
    if (!s.video_codec.empty()) std::cout << "videos: " << *out << "/videos (" << s.video_codec << ")\n";
    std::cout << "report: " << s.report_md.string() << "\n";
  });
}

}  // namespace ldt::cli
