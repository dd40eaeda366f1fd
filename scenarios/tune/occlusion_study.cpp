#include "scenarios/tune/occlusion_study.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/line_chart.h"
#include "common/text.h"
#include "motchallenge/mot_file.h"
#include "motchallenge/sequence_folders.h"
#include "scenarios/tune/tune_cache.h"
#include "scenarios/tune/tune_outputs.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;
namespace {

double PathLength(const sim::PeopleGroupSpec& g) {
  double length = 0;
  sim::FloorPoint at = *g.spawn_point;
  for (const sim::FloorPoint& p : g.waypoints) {
    length += std::hypot(p.x - at.x, p.y - at.y);
    at = p;
  }
  return length;
}

// one line per series over evenly spaced x labels
cv::Mat SeriesPlot(const std::string& title, const std::vector<std::string>& x_labels,
                   const std::vector<std::pair<std::string, std::vector<double>>>& series) {
  std::vector<LineSeries> lines;
  for (const auto& [name, values] : series) {
    LineSeries line{name, {}, values};
    for (size_t i = 0; i < values.size(); ++i) line.x.push_back(static_cast<double>(i));
    lines.push_back(std::move(line));
  }
  LineChartSpec spec;
  spec.title = title;
  spec.x_categories = x_labels;
  return DrawLineChart(spec, lines);
}

}  // namespace

int LongestOcclusion(const fs::path& gt_file) {
  // (frame, visibility) of each person, from frame,id,left,top,width,height,conf,class,visibility
  std::map<long long, std::vector<std::pair<int, double>>> rows;
  for (const mot::MotRow& row : mot::ReadMotFile(gt_file, mot::MotFileKind::kGroundTruth).rows) {
    if (row.visibility < 0) continue;  // no visibility column
    rows[row.id].push_back({row.frame, row.visibility});
  }
  int longest = 0;
  for (auto& [id, r] : rows) {
    std::sort(r.begin(), r.end());
    int run = 0, last = -10;
    for (const auto& [frame, vis] : r) {
      if (vis < 0.1)
        run = frame == last + 1 ? run + 1 : 1;
      else
        run = 0;
      if (vis < 0.1) last = frame;
      longest = std::max(longest, run);
    }
  }
  return longest;
}

ScenarioSpec RetimeCrossing(const ScenarioSpec& spec, double speed_mps) {
  ScenarioSpec s = spec;
  double start = 1.0;
  int walkers = 0;
  for (sim::PeopleGroupSpec& g : s.crowd.groups) {
    if (!g.speed || g.waypoints.empty() || !g.spawn_point) continue;
    g.speed = speed_mps;
    g.start_time = start;
    start += PathLength(g) / speed_mps + 1.0;
    ++walkers;
  }
  if (walkers == 0)
    throw InputError(
        spec.source +
        ": --study occlusion needs walkers with spawn, waypoints and speed (a crossing scenario)");
  s.frames = static_cast<int>(std::ceil(start * s.fps));
  return s;
}

std::string RunOcclusionStudy(const OcclusionStudyOptions& o) {
  if (o.tune.scenarios.size() != 1)
    throw InputError("--study occlusion takes one SCENARIO (the crossing scenario)");
  if (o.tune.axes.size() != 1)
    throw InputError("--study occlusion takes one --grid parameter (e.g. n_reid=0,5,10,20,40)");
  if (o.occlusion_frames.empty())
    throw InputError("--occlusion: give frame counts, e.g. 5,10,20,40,60");
  for (int l : o.occlusion_frames)
    if (l < 1 || l > 1000)
      throw InputError("--occlusion " + std::to_string(l) + ": must be in [1, 1000] frames");
  CheckTuneOptions(o.tune);
  const ScenarioSpec& base = o.tune.scenarios.front();

  // calibration: the occlusion length at walker speed 1 m/s, measured from the ground truth
  CaptureOptions capture;
  const fs::path calib = o.tune.out / "calibration";
  const CachedScenario c =
      CaptureScenario(RetimeCrossing(base, 1.0), RunConfig{}, capture, calib / "gt");
  const int frames_at_1mps =
      LongestOcclusion(mot::GroundTruthPath(calib / "gt" / c.sequences.front().desc.name));
  if (frames_at_1mps < 1)
    throw InputError(base.source +
                     ": no full occlusion found at 1 m/s (is it a crossing scenario?)");

  const GridAxis& axis = o.tune.axes.front();
  std::string csv =
      "occlusion_target,occlusion_measured,walker_speed," + axis.name + ",IDF1,IDSW,MOTA,HOTA\n";
  std::string md =
      "# Occlusion study: " + o.tune.tracker + " " + axis.name + " on " + base.name + "\n\n" +
      "Full occlusion of " + std::to_string(frames_at_1mps) +
      " frames at 1 m/s (calibration); walker speed = " + std::to_string(frames_at_1mps) +
      " / target frames m/s.\n\n| occlusion (target) | occlusion (measured) | speed m/s | " +
      axis.name + " | IDF1 | IDSW | MOTA | HOTA |\n|---|---|---|---|---|---|---|---|\n";
  std::vector<std::pair<std::string, std::vector<double>>> idf1, idsw;
  for (int target : o.occlusion_frames) {
    const double speed = std::min(3.0, static_cast<double>(frames_at_1mps) / target);
    TuneOptions t = o.tune;
    t.scenarios = {RetimeCrossing(base, speed)};
    t.out = o.tune.out / ("L" + std::to_string(target));
    const TuneResult r = RunTune(t);
    WriteTuneOutputs(r, t.out);
    const fs::path gt_dir = t.out / "cache" / (base.name + "-s" + std::to_string(base.seed)) / "gt";
    int measured = 0;
    for (const auto& e : fs::directory_iterator(gt_dir))
      measured = std::max(measured, LongestOcclusion(e.path() / "gt" / "gt.txt"));
    idf1.push_back({"L=" + std::to_string(measured), {}});
    idsw.push_back({"L=" + std::to_string(measured), {}});
    for (const TuneRow& row : r.rows) {
      csv += std::to_string(target) + "," + std::to_string(measured) + "," + FormatFixed(speed, 3) +
             "," + row.values[0] + "," + FormatFixed(row.metrics.at("IDF1"), 6) + "," +
             std::to_string(static_cast<long long>(row.metrics.at("IDSW"))) + "," +
             FormatFixed(row.metrics.at("MOTA"), 6) + "," + FormatFixed(row.metrics.at("HOTA"), 6) +
             "\n";
      md += "| " + std::to_string(target) + " | " + std::to_string(measured) + " | " +
            FormatFixed(speed, 3) + " | " + row.values[0] + " | " +
            FormatFixed(row.metrics.at("IDF1"), 4) + " | " +
            std::to_string(static_cast<long long>(row.metrics.at("IDSW"))) + " | " +
            FormatFixed(row.metrics.at("MOTA"), 4) + " | " +
            FormatFixed(row.metrics.at("HOTA"), 4) + " |\n";
      idf1.back().second.push_back(row.metrics.at("IDF1"));
      idsw.back().second.push_back(row.metrics.at("IDSW"));
    }
  }
  WriteFileAtomic(o.tune.out / "study.csv", csv);
  WriteFileAtomic(o.tune.out / "study.md", md);
  for (const auto& [name, series] :
       {std::pair{std::string("IDF1"), idf1}, std::pair{std::string("IDSW"), idsw}}) {
    std::vector<unsigned char> png;
    cv::imencode(".png",
                 SeriesPlot(name + " vs " + axis.name + " (" + o.tune.tracker +
                                "), one line per occlusion length",
                            axis.values, series),
                 png);
    WriteFileAtomic(o.tune.out / ("study_" + name + ".png"), png);
  }
  return md;
}

}  // namespace ldt::scenarios
