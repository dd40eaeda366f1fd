// The TUD-Campus reference: every field TrackEval reports must match to 1e-9.
#include <gtest/gtest.h>

#include <algorithm>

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

// Issue 13 case 6: memory follows the rows, not the sequence length. The same rows spread over a
// 71-million-frame sequence (frame f at (f - 1) * 1e6 + 1; the old dense timesteps took ~10 GB)
// and read in reverse order score every TrackEval field the same except CLR_Frames.
TEST(TudCampus, SpreadOverAHugeSequenceScoresTheSame) {
  auto expected = nlohmann::json::parse(ReadFile(kDir + "expected-trackeval.json"));
  mot::MotFile gt = mot::ReadMotFile(kDir + "gt.txt", mot::MotFileKind::kGroundTruth);
  mot::MotFile res = mot::ReadMotFile(kDir + "test.txt", mot::MotFileKind::kResult);
  for (mot::MotFile* f : {&gt, &res}) {
    for (mot::MotRow& row : f->rows) row.frame = (row.frame - 1) * 1000000 + 1;
    std::reverse(f->rows.begin(), f->rows.end());
  }
  const int length = 71000000;
  const SequenceData data = PreprocessSequence(gt, res, length, Benchmark::kMOT15, "TUD-Campus");
  EXPECT_EQ(data.num_timesteps, length);
  EXPECT_EQ(data.NumStored(), 71);
  EXPECT_EQ(data.timesteps[1], 1000000);
  expected["CLR_Frames"] = length;
  expected["seq_length"] = length;
  expected["FP_per_frame"] = 13.0 / length;
  ExpectMatchesReference(SequenceToJson(EvaluateSequence(data), Benchmark::kMOT15), expected, 1e-9);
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
