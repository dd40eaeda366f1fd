#pragma once
// `ldtrack regress`: every suite scenario that carries expectations for the chosen tier is run
// headless through the run library (one run per scenario and detector, all its trackers on
// identical frames), scored by the project's evaluator and compared with its thresholds.
//
// OUT/runs/<scenario>-s<seed>-<detector>/   the `ldtrack run` output of each item (no videos)
// OUT/regress.json                          every case with its checks (what `ldtrack merge` reads)
// OUT/regress.md                            the table
// Work items (scenario x seed x detector) are sorted by the key "<scenario>|s<seed>|<detector>"
// and sharded with --shard K/N (scenarios/shard/shard.h).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "metrics/sequence_metrics.h"
#include "scenarios/scenario/expectation_spec.h"
#include "scenarios/shard/shard.h"

namespace ldt::scenarios {

struct RegressOptions {
  std::filesystem::path suite = "scenarios/suite";  // folder of scenario *.yaml files (or one file)
  std::vector<std::string> trackers;  // only these trackers' expectations (empty: all)
  std::string tier = "full";          // "short" or "full"
  ShardSpec shard;
  std::filesystem::path out;
  bool progress = true;
};

/// One metric comparison and what was measured.
struct CheckResult {
  MetricExpectation expectation;
  double value = 0;
  bool pass = false;
};

/// One scenario x tracker test case.
struct RegressCase {
  std::string scenario, tracker, detector, tier;
  uint64_t seed = 0;
  int frames = 0;
  std::vector<std::string> cameras;
  std::vector<CheckResult> checks;
  std::string error;   // non-empty: the run failed (an InputError message)
  double seconds = 0;  // wall time of the scenario run this case belongs to
  bool Passed() const;
  /// Stable sort key "<scenario>|s<seed>|<detector>|<tracker>".
  std::string Key() const;
};

struct RegressResult {
  std::string tier;
  std::string shard = "1/1";
  std::vector<RegressCase> cases;  // sorted by Key()
  // keys "<scenario>|s<seed>|<detector>" of every work item of the whole (unsharded) run, so a
  // merge can tell which items a missing shard held; empty in regress.json files that predate it
  std::vector<std::string> all_items;
  int Failures() const;
};

/// A metric of an evaluation by expectation name (ExpectationMetricNames(); ratios as fractions).
double MetricValue(const metrics::SequenceMetrics& m, const std::string& name);

/// Runs the regression. Throws ldt::InputError for a bad suite, tier, tracker name or OUT.
/// Cases whose run fails record the error (and fail) instead of stopping the others.
RegressResult RunRegression(const RegressOptions& options);

/// "FAIL <scenario> <tracker> <metric> <value> <negated op> <threshold>" per failing check, and
/// "FAIL <scenario> <tracker> error: <message>" per failed run; in case order.
std::vector<std::string> FailureLines(const RegressResult& result);
/// The failure message of one case (its FailureLines joined by "; "), empty when it passed.
std::string CaseFailureMessage(const RegressCase& c);

/// Markdown table: scenario, tracker, detector, each check "metric value op threshold", verdict.
std::string RegressTable(const RegressResult& result);

/// regress.json round trip (what `ldtrack merge` combines).
nlohmann::json RegressToJson(const RegressResult& result);
RegressResult RegressFromJson(const nlohmann::json& json, const std::string& file);

/// Writes OUT/regress.json and OUT/regress.md (and `junit` when non-empty).
void WriteRegressOutputs(const RegressResult& result, const std::filesystem::path& out,
                         const std::filesystem::path& junit);

}  // namespace ldt::scenarios
