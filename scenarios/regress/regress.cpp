#include "scenarios/regress/regress.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "metrics/evaluation.h"
#include "metrics/hota.h"
#include "scenarios/regress/junit.h"
#include "scenarios/run/run_tracking.h"
#include "scenarios/scenario/expectation_parse.h"
#include "scenarios/scenario/scenario_loader.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;
namespace {

bool IsCount(const std::string& metric) {
  return metric == "IDSW" || metric == "Frag" || metric == "MT" || metric == "ML" ||
         metric == "FP" || metric == "FN";
}

// a measured value as the FAIL lines and the table print it
std::string FormatValue(const std::string& metric, double v) {
  if (IsCount(metric)) return std::to_string(static_cast<long long>(std::llround(v)));
  return FormatFixed(v, 4);
}

std::string FormatThreshold(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

std::string Negated(const std::string& op) {
  if (op == ">=") return "<";
  if (op == "<=") return ">";
  if (op == ">") return "<=";
  if (op == "<") return ">=";
  return "!=";
}

// suite scenarios: DIR/*.yaml sorted by file name, or one file
std::vector<ScenarioSpec> LoadSuite(const fs::path& suite) {
  if (!fs::exists(suite))
    throw InputError("--suite " + suite.string() + ": no such file or folder");
  std::vector<fs::path> files;
  if (fs::is_directory(suite)) {
    for (const auto& e : fs::directory_iterator(suite))
      if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  } else {
    files.push_back(suite);
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw InputError("--suite " + suite.string() + ": holds no *.yaml scenario files");
  std::vector<ScenarioSpec> specs;
  for (const fs::path& f : files) specs.push_back(LoadScenarioFile(f.string()));
  return specs;
}

// one run: a scenario at one seed with one detector, and the expectations it checks
struct WorkItem {
  const ScenarioSpec* spec = nullptr;
  std::string detector;
  std::vector<TrackerExpectation> expectations;
  std::string Key() const {
    return spec->name + "|s" + std::to_string(spec->seed) + "|" + detector;
  }
};

}  // namespace

bool RegressCase::Passed() const {
  if (!error.empty()) return false;
  return std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.pass; });
}

std::string RegressCase::Key() const {
  return scenario + "|s" + std::to_string(seed) + "|" + detector + "|" + tracker;
}

int RegressResult::Failures() const {
  return static_cast<int>(
      std::count_if(cases.begin(), cases.end(), [](const RegressCase& c) { return !c.Passed(); }));
}

double MetricValue(const metrics::SequenceMetrics& m, const std::string& name) {
  if (name == "HOTA") return metrics::AlphaMean(m.hota.HOTA);
  if (name == "DetA") return metrics::AlphaMean(m.hota.DetA);
  if (name == "AssA") return metrics::AlphaMean(m.hota.AssA);
  if (name == "LocA") return metrics::AlphaMean(m.hota.LocA);
  if (name == "MOTA") return m.clear.MOTA;
  if (name == "MOTP") return m.clear.MOTP;
  if (name == "MODA") return m.clear.MODA;
  if (name == "IDF1") return m.identity.IDF1;
  if (name == "IDP") return m.identity.IDP;
  if (name == "IDR") return m.identity.IDR;
  if (name == "IDSW") return m.clear.IDSW;
  if (name == "Frag") return m.clear.Frag;
  if (name == "MT") return m.clear.MT;
  if (name == "ML") return m.clear.ML;
  if (name == "FP") return m.clear.CLR_FP;
  if (name == "FN") return m.clear.CLR_FN;
  throw InputError("unknown metric '" + name +
                   "' (metrics: " + Join(ExpectationMetricNames(), ", ") + ")");
}

namespace {

// work items: scenario (at its tier, from `tiered`) x detector, with the expectations of the
// chosen trackers
std::vector<WorkItem> MakeWorkItems(const std::vector<ScenarioSpec>& tiered,
                                    const RegressOptions& o) {
  std::vector<WorkItem> items;
  for (const ScenarioSpec& spec : tiered) {
    std::map<std::string, WorkItem> by_detector;
    for (const TrackerExpectation& e : TierExpectations(spec, o.tier)) {
      if (!o.trackers.empty() &&
          std::find(o.trackers.begin(), o.trackers.end(), e.tracker) == o.trackers.end())
        continue;
      WorkItem& item = by_detector[e.detector];
      item.spec = &spec;
      item.detector = e.detector;
      item.expectations.push_back(e);
    }
    for (auto& [d, item] : by_detector) items.push_back(std::move(item));
  }
  return items;
}

// one case per expectation of `w`, scored from the run in `run_out` (or carrying its error)
std::vector<RegressCase> ScoreWorkItem(const WorkItem& w, const RegressOptions& o,
                                       const fs::path& run_out, double seconds,
                                       const std::string& error) {
  const ScenarioSpec& spec = *w.spec;
  std::vector<RegressCase> cases;
  for (const TrackerExpectation& e : w.expectations) {
    RegressCase c;
    c.scenario = spec.name;
    c.tracker = e.tracker;
    c.detector = w.detector;
    c.tier = o.tier;
    c.seed = spec.seed;
    c.frames = spec.frames;
    c.cameras = spec.cameras;
    c.seconds = seconds;
    c.error = error;
    if (error.empty()) {
      try {
        const auto inputs =
            metrics::ResolveSequences(run_out / "gt", run_out / "trackers", e.tracker);
        metrics::EvalOptions eval;
        eval.benchmark = metrics::Benchmark::kMOT17;
        const metrics::EvaluationReport report = metrics::Evaluate(inputs, eval, e.tracker);
        for (const MetricExpectation& m : e.checks) {
          CheckResult r;
          r.expectation = m;
          r.value = MetricValue(report.combined, m.metric);
          r.pass = m.Holds(r.value);
          c.checks.push_back(r);
        }
      } catch (const InputError& ex) {
        c.error = ex.what();
      }
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

// runs work item `w` (its trackers on its detector) and scores it
std::vector<RegressCase> RunWorkItem(const WorkItem& w, const RegressOptions& o) {
  const ScenarioSpec& spec = *w.spec;
  RunOptions run;
  run.scenario = spec;
  for (const TrackerExpectation& e : w.expectations) run.trackers.push_back(e.tracker);
  run.detector = w.detector;
  run.out = o.out / "runs" / (spec.name + "-s" + std::to_string(spec.seed) + "-" + w.detector);
  run.force = true;
  run.video = false;
  run.progress = false;
  std::string error;
  const auto start = std::chrono::steady_clock::now();
  try {
    RunTracking(run);
  } catch (const InputError& e) {
    error = e.what();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return ScoreWorkItem(w, o, run.out, seconds, error);
}

}  // namespace

RegressResult RunRegression(const RegressOptions& o) {
  if (o.tier != "short" && o.tier != "full")
    throw InputError("--tier " + o.tier + ": expected short or full");
  const std::vector<std::string> known = ExpectationTrackerNames();
  for (const std::string& t : o.trackers)
    if (std::find(known.begin(), known.end(), t) == known.end())
      throw InputError("--trackers: unknown tracker '" + t +
                       "' (valid trackers: " + Join(known, ", ") + ")");
  if (o.out.empty()) throw InputError("give -o OUT");
  const std::vector<ScenarioSpec> suite = LoadSuite(o.suite);

  std::vector<ScenarioSpec> tiered;
  tiered.reserve(suite.size());
  for (const ScenarioSpec& spec : suite) {
    const auto& expectations = TierExpectations(spec, o.tier);
    if (expectations.empty()) continue;
    tiered.push_back(ApplyTier(spec, o.tier));
  }
  const std::vector<WorkItem> items = MakeWorkItems(tiered, o);
  std::vector<std::string> keys;
  for (const WorkItem& w : items) keys.push_back(w.Key());

  RegressResult result;
  result.tier = o.tier;
  result.shard = o.shard.Text();
  result.all_items = keys;
  std::sort(result.all_items.begin(), result.all_items.end());
  const std::vector<size_t> mine = ShardByKey(keys, o.shard);
  size_t done = 0;
  for (size_t index : mine) {
    const WorkItem& w = items[index];
    if (o.progress)
      std::cerr << "[" << ++done << "/" << mine.size() << "] " << w.spec->name << " (" << o.tier
                << " tier, " << w.spec->frames << " frames, " << Join(w.spec->cameras, ",")
                << "; detector " << w.detector << ")\n";
    for (RegressCase& c : RunWorkItem(w, o)) result.cases.push_back(std::move(c));
  }
  std::stable_sort(result.cases.begin(), result.cases.end(),
                   [](const RegressCase& a, const RegressCase& b) { return a.Key() < b.Key(); });
  return result;
}

std::vector<std::string> FailureLines(const RegressResult& r) {
  std::vector<std::string> lines;
  for (const RegressCase& c : r.cases) {
    if (!c.error.empty()) {
      lines.push_back("FAIL " + c.scenario + " " + c.tracker + " error: " + c.error);
      continue;
    }
    for (const CheckResult& k : c.checks)
      if (!k.pass)
        lines.push_back("FAIL " + c.scenario + " " + c.tracker + " " + k.expectation.metric + " " +
                        FormatValue(k.expectation.metric, k.value) + " " +
                        Negated(k.expectation.op) + " " + FormatThreshold(k.expectation.threshold));
  }
  return lines;
}

std::string CaseFailureMessage(const RegressCase& c) {
  RegressResult one;
  one.cases.push_back(c);
  return Join(FailureLines(one), "; ");
}

std::string RegressTable(const RegressResult& r) {
  std::string t = "| Scenario | Tracker | Detector | Checks | Verdict |\n|---|---|---|---|---|\n";
  for (const RegressCase& c : r.cases) {
    std::string checks;
    for (const CheckResult& k : c.checks)
      checks += (checks.empty() ? "" : ", ") + k.expectation.metric + " " +
                FormatValue(k.expectation.metric, k.value) + " " + k.expectation.op + " " +
                FormatThreshold(k.expectation.threshold) + (k.pass ? "" : " (FAIL)");
    if (!c.error.empty()) checks = "error: " + c.error;
    t += "| " + c.scenario + " | " + c.tracker + " | " + c.detector + " | " + checks + " | " +
         (c.Passed() ? "pass" : "FAIL") + " |\n";
  }
  return t;
}

nlohmann::json RegressToJson(const RegressResult& r) {
  nlohmann::json cases = nlohmann::json::array();
  for (const RegressCase& c : r.cases) {
    nlohmann::json checks = nlohmann::json::array();
    for (const CheckResult& k : c.checks)
      checks.push_back({{"metric", k.expectation.metric},
                        {"op", k.expectation.op},
                        {"threshold", k.expectation.threshold},
                        {"value", k.value},
                        {"pass", k.pass}});
    cases.push_back({{"scenario", c.scenario},
                     {"tracker", c.tracker},
                     {"detector", c.detector},
                     {"tier", c.tier},
                     {"seed", c.seed},
                     {"frames", c.frames},
                     {"cameras", c.cameras},
                     {"checks", checks},
                     {"error", c.error},
                     {"seconds", c.seconds},
                     {"pass", c.Passed()}});
  }
  return {{"tool", "ldtrack regress"},
          {"tier", r.tier},
          {"shard", r.shard},
          {"items", r.all_items},
          {"cases", cases}};
}

RegressResult RegressFromJson(const nlohmann::json& j, const std::string& file) {
  try {
    RegressResult r;
    if (j.at("tool").get<std::string>() != "ldtrack regress")
      throw InputError(file + ": not a regress.json");
    r.tier = j.at("tier").get<std::string>();
    r.shard = j.at("shard").get<std::string>();
    if (j.contains("items")) r.all_items = j.at("items").get<std::vector<std::string>>();
    for (const auto& jc : j.at("cases")) {
      RegressCase c;
      c.scenario = jc.at("scenario").get<std::string>();
      c.tracker = jc.at("tracker").get<std::string>();
      c.detector = jc.at("detector").get<std::string>();
      c.tier = jc.at("tier").get<std::string>();
      c.seed = jc.at("seed").get<uint64_t>();
      c.frames = jc.at("frames").get<int>();
      c.cameras = jc.at("cameras").get<std::vector<std::string>>();
      c.error = jc.at("error").get<std::string>();
      c.seconds = jc.at("seconds").get<double>();
      for (const auto& jk : jc.at("checks")) {
        CheckResult k;
        k.expectation.metric = jk.at("metric").get<std::string>();
        k.expectation.op = jk.at("op").get<std::string>();
        k.expectation.threshold = jk.at("threshold").get<double>();
        k.value = jk.at("value").get<double>();
        k.pass = jk.at("pass").get<bool>();
        c.checks.push_back(k);
      }
      r.cases.push_back(std::move(c));
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": malformed regress.json: " + e.what());
  }
}

void WriteRegressOutputs(const RegressResult& r, const fs::path& out, const fs::path& junit) {
  WriteFileAtomic(out / "regress.json", RegressToJson(r).dump(2) + "\n");
  std::string md =
      "# ldtrack regress (tier " + r.tier + ", shard " + r.shard + ")\n\n" + RegressTable(r) + "\n";
  const auto lines = FailureLines(r);
  md += std::to_string(r.cases.size() - r.Failures()) + " of " + std::to_string(r.cases.size()) +
        " cases pass\n";
  for (const std::string& l : lines) md += "\n    " + l;
  WriteFileAtomic(out / "regress.md", md + "\n");
  if (!junit.empty()) WriteFileAtomic(junit, JUnitXml(r));
}

}  // namespace ldt::scenarios
