// Expectations and tiers in scenario files; a failing expectation fails with the right message;
// JUnit XML; `ldtrack regress` end to end on a tiny scenario.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "scenarios/regress/junit.h"
#include "scenarios/regress/regress.h"
#include "scenarios/scenario/expectation_parse.h"
#include "scenarios/scenario/scenario_loader.h"

namespace ldt::scenarios {
namespace {
namespace fs = std::filesystem;

// a tiny scenario: 6 frames, one camera at 160x120, two people
std::string TinyScenario(const std::string& name, const std::string& extra) {
  return "name: " + name +
         "\nscene: corridor\nframes: 30\nseed: 3\ncameras: [front, back]\n"
         "robot:\n  motion: {type: still, pose: [0, 0, 0]}\n"
         "people:\n  - {count: 1, spawn: [3.0, 0.3], behaviour: stand}\n"
         "  - {count: 1, spawn: [2.5, -1.0], waypoints: [[2.5, 1.0]], speed: 0.8}\n"
         "render: {width: 160, height: 120, offsamples: 0, shadows: false}\n" +
         extra;
}

std::string ParseError(const std::string& yaml) {
  try {
    ParseScenario(yaml, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ExpectationTest, ParsesExpectationsAndTiers) {
  const ScenarioSpec s = ParseScenario(TinyScenario("tiny", R"(expectations:
  bytetrack: {MOTA: ">= 0.55", IDF1: ">= 0.5", IDSW: "<= 12"}
  sort: {detector: sim, MOTA: "> 0.1"}
tiers:
  short:
    frames: 6
    cameras: [front]
    width: 80
    height: 60
    expectations:
      sort: {HOTA: ">= 0.2"}
)"),
                                       "t.yaml");
  ASSERT_EQ(s.expectations.size(), 2u);
  EXPECT_EQ(s.expectations[0].tracker, "bytetrack");
  ASSERT_EQ(s.expectations[0].checks.size(), 3u);
  EXPECT_EQ(s.expectations[0].checks[2].metric, "IDSW");
  EXPECT_EQ(s.expectations[0].checks[2].op, "<=");
  EXPECT_EQ(s.expectations[0].checks[2].threshold, 12);
  EXPECT_EQ(s.expectations[1].detector, "sim");
  const ScenarioSpec t = ApplyTier(s, "short");
  EXPECT_EQ(t.frames, 6);
  EXPECT_EQ(t.cameras, (std::vector<std::string>{"front"}));
  EXPECT_EQ(t.robot.cameras.front().width, 80);
  EXPECT_EQ(TierExpectations(s, "short").at(0).checks.at(0).metric, "HOTA");
  EXPECT_EQ(TierExpectations(s, "full").size(), 2u);
  EXPECT_EQ(ApplyTier(s, "full").frames, 30);
}

TEST(ExpectationTest, BadExpectationsNameFileLineAndKey) {
  EXPECT_EQ(ParseError(TinyScenario("tiny", "expectations:\n  bytetrack: {MOTA: \"about 0.5\"}\n")),
            "t.yaml:13: expectations.bytetrack.MOTA: expected \"<op> <number>\" with op >=, <=, >, "
            "< or ==, got \"about 0.5\"");
  EXPECT_EQ(
      ParseError(TinyScenario("tiny", "expectations:\n  bytetrack: {MOTA: \">= high\"}\n")),
      "t.yaml:13: expectations.bytetrack.MOTA: expected a number after \">=\", got \">= high\"");
  EXPECT_NE(ParseError(TinyScenario("tiny", "expectations:\n  bytetrak: {MOTA: \">= 0.5\"}\n"))
                .find("expectations.bytetrak: unknown key"),
            std::string::npos);
  EXPECT_NE(ParseError(TinyScenario("tiny", "expectations:\n  sort: {MOTAA: \">= 0.5\"}\n"))
                .find("expectations.sort.MOTAA: unknown key"),
            std::string::npos);
  EXPECT_NE(ParseError(TinyScenario("tiny", "tiers:\n  short: {cameras: [top]}\n"))
                .find("tiers.short.cameras: robot has no camera \"top\""),
            std::string::npos);
  EXPECT_NE(ParseError(TinyScenario("tiny", "tiers:\n  quick: {frames: 5}\n"))
                .find("tiers.quick: unknown key"),
            std::string::npos);
}

RegressCase Case(const std::string& scenario, const std::string& tracker, double mota) {
  RegressCase c;
  c.scenario = scenario;
  c.tracker = tracker;
  c.detector = "sim";
  c.tier = "full";
  MetricExpectation m{"MOTA", ">=", 0.55};
  c.checks.push_back({m, mota, m.Holds(mota)});
  MetricExpectation idsw{"IDSW", "<=", 12};
  c.checks.push_back({idsw, 14, idsw.Holds(14)});
  return c;
}

TEST(RegressTest, FailingExpectationNamesScenarioMetricValueAndThreshold) {
  RegressResult r;
  r.tier = "full";
  r.cases.push_back(Case("rcpc1_guide_corridor", "bytetrack", 0.41));
  EXPECT_EQ(FailureLines(r),
            (std::vector<std::string>{"FAIL rcpc1_guide_corridor bytetrack MOTA 0.4100 < 0.55",
                                      "FAIL rcpc1_guide_corridor bytetrack IDSW 14 > 12"}));
  EXPECT_EQ(r.Failures(), 1);
  const std::string xml = JUnitXml(r);
  EXPECT_NE(xml.find("<testcase classname=\"rcpc1_guide_corridor\" name=\"bytetrack\""),
            std::string::npos);
  EXPECT_NE(
      xml.find("<failure message=\"FAIL rcpc1_guide_corridor bytetrack MOTA 0.4100 &lt; 0.55; "
               "FAIL rcpc1_guide_corridor bytetrack IDSW 14 &gt; 12\">"),
      std::string::npos);
  // and back through regress.json unchanged
  EXPECT_EQ(RegressToJson(RegressFromJson(RegressToJson(r), "x")).dump(), RegressToJson(r).dump());
}

TEST(RegressTest, RunsTheSuiteAndReportsFailures) {
  const fs::path dir = fs::temp_directory_path() / "ldtrack_regress_test";
  fs::remove_all(dir);
  WriteFileAtomic(
      dir / "suite" / "tiny_pass.yaml",
      TinyScenario("tiny_pass",
                   "tiers:\n  short:\n    frames: 6\n    cameras: [front]\n"
                   "    expectations:\n      sort: {MOTA: \">= -10\", IDSW: \"<= 100\"}\n"));
  WriteFileAtomic(dir / "suite" / "tiny_fail.yaml",
                  TinyScenario("tiny_fail",
                               "tiers:\n  short:\n    frames: 6\n    cameras: [front]\n"
                               "    expectations:\n      bytetrack: {MOTA: \">= 1.5\"}\n"));
  WriteFileAtomic(dir / "suite" / "tiny_none.yaml", TinyScenario("tiny_none", ""));
  RegressOptions o;
  o.suite = dir / "suite";
  o.tier = "short";
  o.out = dir / "out";
  o.progress = false;
  const RegressResult r = RunRegression(o);
  ASSERT_EQ(r.cases.size(), 2u);  // tiny_none has no expectations
  EXPECT_EQ(r.cases[0].scenario, "tiny_fail");
  EXPECT_FALSE(r.cases[0].Passed());
  EXPECT_TRUE(r.cases[1].Passed()) << CaseFailureMessage(r.cases[1]);
  EXPECT_EQ(r.cases[1].frames, 6);
  const auto lines = FailureLines(r);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("FAIL tiny_fail bytetrack MOTA ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(" < 1.5"), std::string::npos) << lines[0];

  // shards 1/2 and 2/2 hold one case each
  o.shard = ShardSpec{1, 2};
  o.out = dir / "shard1";
  EXPECT_EQ(RunRegression(o).cases.size(), 1u);

  o.tier = "medium";
  try {
    RunRegression(o);
    ADD_FAILURE() << "no error for a bad tier";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--tier medium: expected short or full");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ldt::scenarios
