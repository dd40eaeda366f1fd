// The TUD-Campus reference: every field TrackEval reports must match to 1e-9.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "metrics/combine.h"
#include "metrics/report.h"

namespace ldt::metrics {
namespace {

const std::string kDir = std::string(LDTRACK_TEST_DATA_DIR) + "/oracle/TUD-Campus/";

SequenceMetrics EvaluateTudCampus(Benchmark benchmark) {
  const mot::MotFile gt = mot::ReadMotFile(kDir + "gt.txt", mot::MotFileKind::kGroundTruth);
  const mot::MotFile res = mot::ReadMotFile(kDir + "test.txt", mot::MotFileKind::kResult);
  const SequenceData data = PreprocessSequence(gt, res, 71, benchmark, "TUD-Campus");
  return EvaluateSequence(data);
}

void ExpectMatchesReference(const nlohmann::json& ours, const nlohmann::json& expected,
                            double tol) {
  for (const auto& [key, value] : expected.items()) {
    ASSERT_TRUE(ours.contains(key)) << "missing field " << key;
    if (value.is_number()) {
      EXPECT_NEAR(ours[key].get<double>(), value.get<double>(), tol) << key;
    } else {
      EXPECT_EQ(ours[key], value) << key;
    }
  }
}

TEST(TudCampus, EveryTrackEvalFieldMatches) {
  const auto expected = nlohmann::json::parse(ReadFile(kDir + "expected-trackeval.json"));
  const SequenceMetrics m = EvaluateTudCampus(Benchmark::kMOT15);
  ExpectMatchesReference(SequenceToJson(m, Benchmark::kMOT15), expected, 1e-9);
  // the values py-motmetrics asserts on the same pair
  EXPECT_NEAR(m.identity.IDF1, 0.557659, 1e-6);
  EXPECT_NEAR(m.clear.MOTA, 0.526462, 1e-6);
  EXPECT_NEAR(1.0 - m.clear.MOTP, 0.277201, 1e-6);
}

TEST(TudCampus, CombiningOneSequenceKeepsItsValues) {
  const auto expected = nlohmann::json::parse(ReadFile(kDir + "expected-trackeval.json"));
  const SequenceMetrics combined = CombineSequences({EvaluateTudCampus(Benchmark::kMOT15)});
  EXPECT_EQ(combined.name, "COMBINED_SEQ");
  ExpectMatchesReference(SequenceToJson(combined, Benchmark::kMOT15), expected, 1e-12);
}

TEST(TudCampus, Mot17RulesRejectGroundTruthWithoutClasses) {
  // MOT15 gt has class -1: distractor preprocessing needs MOTChallenge classes (as in TrackEval)
  try {
    EvaluateTudCampus(Benchmark::kMOT17);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gt.txt:1: gt class -1 is not a MOTChallenge class"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ldt::metrics
