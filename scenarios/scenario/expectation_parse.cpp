#include "scenarios/scenario/expectation_parse.h"

#include <algorithm>

#include "common/error.h"
#include "common/text.h"
#include "robot/camera_spec.h"
#include "scenarios/scenario/scenario_loader.h"

namespace ldt::scenarios {
namespace {

// expectations: {<tracker>: {detector: sim, <METRIC>: "<op> <value>", ...}, ...}
std::vector<TrackerExpectation> ParseExpectationMap(const YamlFields& parent,
                                                    const std::string& key) {
  std::vector<TrackerExpectation> out;
  const YamlFields trackers(parent.Node(key), parent.file(), parent.PathOf(key),
                            ExpectationTrackerNames());
  for (const auto& entry : parent.Node(key)) {
    const std::string name = entry.first.as<std::string>();
    std::vector<std::string> keys = ExpectationMetricNames();
    keys.push_back("detector");
    const YamlFields f = trackers.Child(name, keys);
    TrackerExpectation e;
    e.tracker = name;
    e.detector = f.Choice("detector", {"sim", "hog", "ldtrack"}, "sim");
    for (const auto& item : entry.second) {
      const std::string metric = item.first.as<std::string>();
      if (metric != "detector") e.checks.push_back(ParseThreshold(f, metric));
    }
    if (e.checks.empty()) f.Fail("", "no metric thresholds (e.g. MOTA: \">= 0.5\")");
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

std::vector<std::string> ExpectationMetricNames() {
  return {"HOTA", "DetA", "AssA", "LocA", "MOTA", "MOTP", "MODA", "IDF1",
          "IDP",  "IDR",  "IDSW", "Frag", "MT",   "ML",   "FP",   "FN"};
}

std::vector<std::string> ExpectationTrackerNames() {
  return {"sort", "deepsort", "bytetrack", "ldtrack"};
}

bool MetricExpectation::Holds(double value) const {
  if (op == ">=") return value >= threshold;
  if (op == "<=") return value <= threshold;
  if (op == ">") return value > threshold;
  if (op == "<") return value < threshold;
  return value == threshold;
}

MetricExpectation ParseThreshold(const YamlFields& fields, const std::string& key) {
  const std::string text = Trim(fields.RequiredString(key));
  MetricExpectation e;
  e.metric = key;
  for (const char* op : {">=", "<=", "==", ">", "<"}) {
    if (text.rfind(op, 0) == 0) {
      e.op = op;
      break;
    }
  }
  if (e.op.empty())
    fields.Fail(key, "expected \"<op> <number>\" with op >=, <=, >, < or ==, got \"" + text + "\"");
  const std::optional<double> v = ParseDouble(Trim(text.substr(e.op.size())));
  if (!v) fields.Fail(key, "expected a number after \"" + e.op + "\", got \"" + text + "\"");
  e.threshold = *v;
  return e;
}

void ParseRegressionKeys(const YamlFields& root, ScenarioSpec* spec) {
  if (root.Has("expectations")) spec->expectations = ParseExpectationMap(root, "expectations");
  if (!root.Has("tiers")) return;
  const YamlFields tiers(root.Node("tiers"), root.file(), root.PathOf("tiers"), {"short", "full"});
  for (const auto& entry : root.Node("tiers")) {
    const std::string name = entry.first.as<std::string>();
    const YamlFields f =
        tiers.Child(name, {"frames", "cameras", "width", "height", "expectations"});
    TierSpec t;
    if (f.Has("frames")) {
      t.frames = f.Integer("frames", 0);
      if (*t.frames < 1) f.Fail("frames", "must be >= 1");
    }
    if (f.Has("cameras")) t.cameras = f.StringList("cameras");
    const std::string camera_problem = CameraListProblem(t.cameras, spec->robot.CameraNames());
    if (!camera_problem.empty()) f.Fail("cameras", camera_problem);
    if (f.Has("width")) t.width = f.Integer("width", 0);
    if (f.Has("height")) t.height = f.Integer("height", 0);
    if (t.width && (*t.width < 16 || *t.width > 4096)) f.Fail("width", "must be in [16, 4096] px");
    if (t.height && (*t.height < 16 || *t.height > 4096))
      f.Fail("height", "must be in [16, 4096] px");
    if (f.Has("expectations")) t.expectations = ParseExpectationMap(f, "expectations");
    spec->tiers[name] = std::move(t);
  }
}

ScenarioSpec ApplyTier(const ScenarioSpec& spec, const std::string& tier) {
  if (tier == "full" && spec.tiers.count("full") == 0) return spec;
  const auto it = spec.tiers.find(tier);
  if (it == spec.tiers.end())
    throw InputError(spec.source + ": scenario " + spec.name + " has no tier \"" + tier +
                     "\" (add tiers: {" + tier + ": {...}})");
  const TierSpec& t = it->second;
  ScenarioSpec s = spec;
  if (t.frames) s.frames = *t.frames;
  if (!t.cameras.empty()) s.cameras = t.cameras;
  if (t.width || t.height) {
    for (auto& cam : s.robot.cameras) {
      cam.width = t.width.value_or(cam.width);
      cam.height = t.height.value_or(cam.height);
      robot::ComputeIntrinsics(&cam);
    }
  }
  return s;
}

const std::vector<TrackerExpectation>& TierExpectations(const ScenarioSpec& spec,
                                                        const std::string& tier) {
  const auto it = spec.tiers.find(tier);
  if (it != spec.tiers.end()) return it->second.expectations;
  static const std::vector<TrackerExpectation> kNone;
  return tier == "full" ? spec.expectations : kNone;
}

}  // namespace ldt::scenarios
