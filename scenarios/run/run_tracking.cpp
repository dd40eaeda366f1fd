#include "scenarios/run/run_tracking.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/progress_bar.h"
#include "common/text.h"
#include "metrics/evaluation.h"
#include "metrics/report.h"
#include "motchallenge/mot_writer.h"
#include "motchallenge/sequence_folders.h"
#include "scenarios/run/frame_detector.h"
#include "scenarios/run/frame_source.h"
#include "scenarios/run/overlay_video.h"
#include "scenarios/run/run_report.h"
#include "tracker/factory/tracker_factory.h"
#include "tracker/runtime/compute_threads.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// OUT/.partial-<pid>/: where a run writes until it finishes
constexpr const char* kPartialPrefix = ".partial-";

// True for OUT/.partial-<pid>/ of a process that is still running.
bool IsLiveRunsPartialFolder(const fs::path& p) {
  const std::string name = p.filename().string(), prefix = kPartialPrefix;
  if (name.rfind(prefix, 0) != 0) return false;
  const std::optional<long long> pid = ParseInt(name.substr(prefix.size()));
  if (!pid || *pid <= 0 || *pid > INT32_MAX) return false;
  return ::kill(static_cast<pid_t>(*pid), 0) == 0 || errno == EPERM;
}

// removes the partial folder (and OUT when this run created it) unless the run finished
class PartialOutput {
 public:
  PartialOutput(const fs::path& out) : out_(out) {
    created_out_ = !fs::exists(out_);
    fs::create_directories(out_);
    dir_ = out_ / (kPartialPrefix + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~PartialOutput() {
    std::error_code ec;
    if (!committed_) {
      fs::remove_all(dir_, ec);
      if (created_out_ && IsEmptyFolder(out_)) fs::remove(out_, ec);
    }
  }
  const fs::path& dir() const { return dir_; }
  /// Moves the partial folder's entries into OUT. What an earlier run wrote there (OUT was empty
  /// or --force was given) goes first, so that nothing of it stays beside the new report: its
  /// gt/, trackers/, videos/ (which a --no-video run would leave), detections/, reports, and the
  /// partial folders of runs no longer alive. Other files in OUT are the user's and stay.
  void Commit() {
    static const std::set<std::string> kRunOutputs = {"gt",         "trackers",    "videos",
                                                      "detections", "report.json", "report.md"};
    for (const auto& e : fs::directory_iterator(out_)) {
      const std::string name = e.path().filename().string();
      const bool stale_partial = name.rfind(kPartialPrefix, 0) == 0 && e.path() != dir_ &&
                                 !IsLiveRunsPartialFolder(e.path());
      if (kRunOutputs.count(name) != 0 || stale_partial) fs::remove_all(e.path());
    }
    for (const auto& e : fs::directory_iterator(dir_)) {
      const fs::path target = out_ / e.path().filename();
      if (fs::exists(target)) fs::remove_all(target);
      fs::rename(e.path(), target);
    }
    fs::remove_all(dir_);
    committed_ = true;
  }

 private:
  fs::path out_, dir_;
  bool created_out_ = false, committed_ = false;
};

}  // namespace

void CheckRunOptions(const RunOptions& o) {
  if (o.trackers.empty())
    throw InputError("give at least one --tracker (valid trackers: " +
                     Join(tracker::TrackerNames(), ", ") + ")");
  const std::vector<std::string> valid = tracker::TrackerNames();
  for (size_t k = 0; k < o.trackers.size(); ++k) {
    if (std::find(valid.begin(), valid.end(), o.trackers[k]) == valid.end())
      throw InputError("unknown tracker '" + o.trackers[k] +
                       "' (valid trackers: " + Join(valid, ", ") + ")");
    if (std::find(o.trackers.begin(), o.trackers.begin() + k, o.trackers[k]) !=
        o.trackers.begin() + k)
      throw InputError("tracker '" + o.trackers[k] + "' given twice");
  }
  const std::vector<std::string> detectors = DetectorNames();
  if (std::find(detectors.begin(), detectors.end(), o.detector) == detectors.end())
    throw InputError("unknown detector '" + o.detector +
                     "' (valid detectors: " + Join(detectors, ", ") + ")");
  CheckDetectorOptions(o.detector, o.scenario.has_value(), o.min_score);
  metrics::ParseBenchmark(o.benchmark);
  if (!o.video_tracker.empty() &&
      std::find(o.trackers.begin(), o.trackers.end(), o.video_tracker) == o.trackers.end())
    throw InputError("--video-tracker '" + o.video_tracker +
                     "' is not one of the run's trackers (" + Join(o.trackers, ", ") + ")");
  if (!o.scenario && o.data.empty())
    throw InputError("give a SCENARIO (or none for the default) or --data DIR");
  if (o.out.empty()) throw InputError("give -o OUT");
  if (fs::exists(o.out) && !fs::is_directory(o.out))
    throw InputError(o.out.string() + ": exists and is not a folder");
  if (!IsEmptyFolder(o.out) && !o.force)
    throw InputError(o.out.string() +
                     ": output folder is not empty; use --force to replace its contents");
  o.config.Validate();
}

namespace {

// One run's moving parts: the frames, the detector, one tracker per (tracker, sequence), the
// overlay videos and the text the frame loop accumulates.
struct RunState {
  std::unique_ptr<FrameSource> source;
  std::unique_ptr<FrameDetector> detector;
  std::vector<std::vector<std::unique_ptr<tracker::Tracker>>> trackers;  // [tracker][sequence]
  bool video = false;
  std::string video_tracker;                          // the tracker drawn into the videos
  size_t video_t = 0;                                 // its index
  std::vector<std::unique_ptr<OverlayVideo>> videos;  // [sequence]
  std::vector<std::vector<std::string>> rows;         // [tracker][sequence] MOT results
  std::vector<std::string> detection_rows;            // [sequence] (--save-detections)
};

// the frame source, detector, trackers and videos, after checking the inputs they need
RunState OpenRun(const RunOptions& o, const fs::path& work, RunSummary* summary) {
  RunState r;
  r.source = o.scenario ? MakeOnlineSource(*o.scenario, work / "gt", o.keep_images)
                        : MakeDatasetSource(o.data, o.max_frames, o.cameras, o.seed, work / "gt");
  const std::vector<SequenceDesc>& sequences = r.source->Sequences();
  CheckDetectorInputs(o.detector, sequences, o.scenario.has_value());
  r.video = o.video;
  for (const SequenceDesc& d : sequences) {
    if (d.has_images) continue;
    for (const std::string& t : o.trackers)
      if (tracker::TrackerNeedsImages(t))
        throw InputError(d.dir.string() + ": no image folder (img1/): tracker " + t +
                         " reads the images");
    if (r.video) {
      r.video = false;
      summary->notes.push_back("no overlay videos: " + d.dir.string() +
                               " has no image folder (img1/)");
    }
  }
  r.detector = MakeFrameDetector(o.detector, o.config, r.source->Seed());
  const size_t nt = o.trackers.size(), ns = sequences.size();
  r.trackers.resize(nt);
  tracker::TrackerConfigs configs = o.config.trackers;
  configs.ldtrack = o.config.ldtrack;
  configs.ldtrack_seed = r.source->Seed();
  for (size_t t = 0; t < nt; ++t)
    for (size_t s = 0; s < ns; ++s)
      r.trackers[t].push_back(tracker::MakeTracker(o.trackers[t], configs));
  r.video_tracker = o.video_tracker.empty() ? o.trackers.front() : o.video_tracker;
  r.video_t = std::find(o.trackers.begin(), o.trackers.end(), r.video_tracker) - o.trackers.begin();
  if (r.video) {
    fs::create_directories(work / "videos");
    for (const SequenceDesc& d : sequences)
      r.videos.push_back(
          std::make_unique<OverlayVideo>(work / "videos" / d.name, d.fps, d.width, d.height));
  }
  r.rows.assign(nt, std::vector<std::string>(ns));
  r.detection_rows.assign(ns, "");
  for (const SequenceDesc& d : sequences) {
    summary->sequences.push_back(d.name);
    summary->frames = std::max(summary->frames, d.length);
  }
  summary->trackers.resize(nt);
  for (size_t t = 0; t < nt; ++t) summary->trackers[t].name = o.trackers[t];
  return r;
}

// one frame of one sequence: the detector once, each tracker on the same detections
void TrackOneFrame(const RunOptions& o, int frame, size_t s, const SequenceFrame& image,
                   RunState* r, RunSummary* summary) {
  auto start = Clock::now();
  std::vector<tracker::Detection> detections = r->detector->Detect(image);
  DropDetectionsBelow(o.min_score, &detections);
  summary->detector_seconds += Since(start);
  if (o.save_detections)
    for (size_t k = 0; k < detections.size(); ++k)
      mot::AppendResultRow(&r->detection_rows[s], frame, static_cast<int>(k) + 1, detections[k].box,
                           detections[k].score);
  tracker::FrameInput input;
  input.image = image.image.empty() ? nullptr : &image.image;
  input.detections = std::move(detections);
  input.frame_index = frame - 1;
  for (size_t t = 0; t < r->trackers.size(); ++t) {
    start = Clock::now();
    const std::vector<tracker::Track> tracks = r->trackers[t][s]->Update(input);
    summary->trackers[t].seconds += Since(start);
    ++summary->trackers[t].frames;
    for (const tracker::Track& track : tracks)
      mot::AppendResultRow(&r->rows[t][s], frame, track.id, track.box, track.score);
    if (r->video && t == r->video_t)
      r->videos[s]->Write(image, tracks,
                          o.trackers[t] + " / " + o.detector + "  frame " + std::to_string(frame));
  }
}

// every frame of every sequence, with a progress bar
void TrackAllFrames(const RunOptions& o, RunState* r, RunSummary* summary) {
  const std::vector<SequenceDesc>& sequences = r->source->Sequences();
  ProgressBar bar(
      "run " + r->source->ScenarioName() + " (" + std::to_string(sequences.size()) + " cameras)",
      summary->frames, "frames/s");
  for (int frame = 1; frame <= summary->frames; ++frame) {
    const auto start = Clock::now();
    const std::vector<SequenceFrame> frames = r->source->Frame(frame);
    summary->source_seconds += Since(start);
    for (size_t s = 0; s < sequences.size(); ++s)
      if (frame <= sequences[s].length) TrackOneFrame(o, frame, s, frames[s], r, summary);
    if (o.progress) {
      std::string status;
      for (const TrackerTiming& t : summary->trackers)
        status += (status.empty() ? "" : ", ") + t.name + " " +
                  FormatFixed(t.seconds > 0 ? t.frames / t.seconds : 0.0, 0) + " f/s";
      bar.Update(frame, status);
    }
  }
  if (o.progress) bar.Finish();
  for (auto& v : r->videos) v->Close();
  if (!r->videos.empty()) summary->video_codec = r->videos.front()->codec();
}

// ground truth and results in TrackEval's layout
void WriteTrackerFiles(const RunOptions& o, const fs::path& work, RunState* r) {
  const std::vector<SequenceDesc>& sequences = r->source->Sequences();
  r->source->FinishGroundTruth();
  for (size_t t = 0; t < o.trackers.size(); ++t)
    for (size_t s = 0; s < sequences.size(); ++s)
      WriteFileAtomic(work / "trackers" / o.trackers[t] / "data" / (sequences[s].name + ".txt"),
                      r->rows[t][s]);
  if (o.save_detections)
    for (size_t s = 0; s < sequences.size(); ++s)
      WriteFileAtomic(work / "detections" / (sequences[s].name + ".txt"), r->detection_rows[s]);
}

// an error about the copy of a dataset's gt.txt or seqinfo.ini in OUT/.partial-<pid>/gt/ names the
// user's file instead (the copy keeps its line numbers)
std::string NameTheUsersFiles(std::string message, const std::vector<SequenceDesc>& sequences,
                              const fs::path& work) {
  const auto replace = [&](const std::string& from, const std::string& to) {
    for (size_t pos = message.find(from); pos != std::string::npos;
         pos = message.find(from, pos + to.size()))
      message.replace(pos, from.size(), to);
  };
  for (const SequenceDesc& d : sequences) {
    if (d.dir.empty()) continue;
    replace(mot::GroundTruthPath(work / "gt" / d.name).string(),
            mot::GroundTruthPath(d.dir).string());
    replace(mot::SeqInfoPath(work / "gt" / d.name).string(), mot::SeqInfoPath(d.dir).string());
  }
  return message;
}

// scores: the project's evaluator (MOT17 preprocessing unless --benchmark says otherwise), on the
// sequences that have ground truth; each tracker's report also goes into *tracker_json
std::vector<TrackerResult> ScoreTrackers(const RunOptions& o,
                                         const std::vector<SequenceDesc>& sequences,
                                         const fs::path& work, RunSummary* summary,
                                         nlohmann::json* tracker_json) {
  for (const SequenceDesc& d : sequences)
    if (!d.has_ground_truth) summary->unscored.push_back(d.name);
  if (!summary->unscored.empty())
    summary->notes.push_back("not scored (no gt/gt.txt): " + Join(summary->unscored, ", "));
  std::vector<TrackerResult> results;
  metrics::EvalOptions eval;
  eval.benchmark = metrics::ParseBenchmark(o.benchmark);
  eval.breakdown = o.breakdown;
  *tracker_json = nlohmann::json::object();
  for (size_t t = 0; t < o.trackers.size(); ++t) {
    std::vector<metrics::SequenceInput> inputs;
    for (const SequenceDesc& d : sequences) {
      if (!d.has_ground_truth) continue;
      metrics::SequenceInput in;
      in.name = d.name;
      in.gt_file = mot::GroundTruthPath(work / "gt" / d.name);
      in.result_file = work / "trackers" / o.trackers[t] / "data" / (d.name + ".txt");
      in.seqinfo = mot::SeqInfoPath(work / "gt" / d.name);
      if (fs::exists(work / "gt" / d.name / "gt" / "extra.csv"))
        in.extra_csv = work / "gt" / d.name / "gt" / "extra.csv";
      inputs.push_back(in);
    }
    if (inputs.empty()) continue;
    TrackerResult r;
    r.name = o.trackers[t];
    try {
      r.report = metrics::Evaluate(inputs, eval, r.name);
    } catch (const InputError& e) {
      throw InputError(NameTheUsersFiles(e.what(), sequences, work));
    }
    const TrackerTiming& timing = summary->trackers[t];
    r.frames_per_second = timing.seconds > 0 ? timing.frames / timing.seconds : 0.0;
    (*tracker_json)[r.name] = metrics::ReportToJson(r.report);
    results.push_back(std::move(r));
  }
  return results;
}

// report.json and report.md
void WriteReports(const RunOptions& o, const RunState& r, const fs::path& work,
                  const std::vector<TrackerResult>& results, const nlohmann::json& tracker_json,
                  RunSummary* summary) {
  const FrameSource& source = *r.source;
  nlohmann::json timing = {{"total_s", summary->total_seconds},
                           {"source_s", summary->source_seconds},
                           {"detector_s", summary->detector_seconds}};
  for (const TrackerTiming& t : summary->trackers)
    timing["trackers"][t.name] = {
        {"update_s", t.seconds},
        {"camera_frames", t.frames},
        {"frames_per_second", t.seconds > 0 ? t.frames / t.seconds : 0.0}};
  const nlohmann::json report = {{"tool", "ldtrack run"},
                                 {"scenario", source.ScenarioName()},
                                 {"source", source.Description()},
                                 {"seed", source.Seed()},
                                 {"detector", o.detector},
                                 {"benchmark", o.benchmark},
                                 {"min_score", o.min_score},
                                 {"unscored_sequences", summary->unscored},
                                 {"notes", summary->notes},
                                 {"frames", summary->frames},
                                 {"sequence_names", summary->sequences},
                                 {"tracker_names", o.trackers},
                                 {"video_tracker", r.video ? r.video_tracker : ""},
                                 {"video_codec", summary->video_codec},
                                 {"trackers", tracker_json},
                                 {"timing", timing}};
  WriteFileAtomic(work / "report.json", report.dump(2) + "\n");
  std::vector<std::string> header = {
      "- scenario: `" + source.ScenarioName() + "` (" + source.Description() + "), seed " +
          std::to_string(source.Seed()) + ", " + std::to_string(summary->frames) + " frames",
      "- sequences: " + Join(summary->sequences, ", "),
      "- detector: `" + o.detector + "`" +
          (o.min_score > 0.0
               ? " (detections below score " + FormatFixed(o.min_score, 2) + " dropped)"
               : "") +
          "; trackers: " + Join(o.trackers, ", "),
      "- evaluation: the project's TrackEval-exact evaluator, " +
          (o.benchmark == "MOT15" ? std::string("MOT15 (no preprocessing)")
                                  : std::string("MOT17 preprocessing (distractors removed)")),
      "- wall time " + FormatFixed(summary->total_seconds, 1) + " s (frames " +
          FormatFixed(summary->source_seconds, 1) + " s, detector " +
          FormatFixed(summary->detector_seconds, 1) + " s)"};
  for (const std::string& note : summary->notes) header.push_back("- note: " + note);
  summary->table =
      results.empty() ? "(no sequence has ground truth: nothing scored)\n" : CombinedTable(results);
  WriteFileAtomic(work / "report.md",
                  ReportMarkdown("ldtrack run: " + source.ScenarioName(), header, results));
}

}  // namespace

RunSummary RunTracking(const RunOptions& o) {
  CheckRunOptions(o);
  // LDTrack and the re-ID CNN run one frame at a time: one thread unless LDTRACK_THREADS says more
  // (two threads on 2 cores were 5x slower than one whenever another process held a core)
  tracker::SetComputeThreads(tracker::ComputeThreadsFromEnv(1));
  const auto run_start = Clock::now();
  PartialOutput partial(o.out);
  const fs::path work = partial.dir();

  RunSummary summary;
  RunState state = OpenRun(o, work, &summary);
  TrackAllFrames(o, &state, &summary);
  WriteTrackerFiles(o, work, &state);
  nlohmann::json tracker_json;
  const std::vector<TrackerResult> results =
      ScoreTrackers(o, state.source->Sequences(), work, &summary, &tracker_json);
  summary.total_seconds = Since(run_start);
  WriteReports(o, state, work, results, tracker_json, &summary);

  partial.Commit();
  summary.report_md = o.out / "report.md";
  return summary;
}

}  // namespace ldt::scenarios
