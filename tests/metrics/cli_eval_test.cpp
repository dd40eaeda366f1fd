// `ldtrack eval` end to end: TrackEval folder layouts, JSON/CSV output, exit codes and messages.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "tests/common/run_ldtrack.h"
#include "tests/common/temp_dir_test.h"
#include "tests/metrics/metrics_test_util.h"

namespace fs = std::filesystem;

namespace {

using ldt::testing::RunLdtrack;
using ldt::testing::RunResult;

class CliEval : public ldt::testing::TempDirTest {
 protected:
  CliEval() : TempDirTest("cli_eval") {}
};

TEST_F(CliEval, TrackEvalLayoutWithTwoSequences) {
  using ldt::metrics::testing::GtRow;
  using ldt::metrics::testing::ResRow;
  // gt/<seq>/gt/gt.txt + seqinfo.ini; trackers/mine/data/<seq>.txt
  for (const std::string seq : {"seqA", "seqB"}) {
    std::string gt, res;
    for (int f = 1; f <= 10; ++f) {
      gt += GtRow(f, 1, 100, 100) + GtRow(f, 2, 400, 100) + GtRow(f, 3, 700, 100, 50, 100, 0, 8);
      res += ResRow(f, 5, 100, 100) + ResRow(f, 9, 700, 100);  // 9 sits on a distractor
      if (seq == "seqB" && f > 5) res += ResRow(f, 6, 400, 100);
    }
    ldt::WriteFileAtomic(root_ / "gt" / seq / "gt" / "gt.txt", gt);
    ldt::WriteFileAtomic(root_ / "gt" / seq / "seqinfo.ini",
                         "[Sequence]\nname=" + seq + "\nseqLength=12\n");
    ldt::WriteFileAtomic(root_ / "trackers" / "mine" / "data" / (seq + ".txt"), res);
    ldt::WriteFileAtomic(
        root_ / "gt" / seq / "gt" / "extra.csv",
        "frame,id,visibility,occluder,lighting,pose,distance\n1,1,0.9,none,0.8,walk,2\n");
  }
  const fs::path json = root_ / "out" / "metrics.json";
  const fs::path csv = root_ / "out" / "metrics.csv";
  const RunResult r = RunLdtrack("eval --gt " + (root_ / "gt").string() + " --res " +
                                 root_.string() + " --benchmark MOT17 --json " + json.string() +
                                 " --csv " + csv.string() + " --breakdown");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("COMBINED_SEQ"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(ldt::ReadFile(json));
  EXPECT_EQ(j["benchmark"], "MOT17");
  EXPECT_EQ(j["tracker"], "mine");
  const auto& a = j["sequences"]["seqA"];
  EXPECT_EQ(a["seq_length"], 12);
  EXPECT_EQ(a["CLR_TP"], 10);
  EXPECT_EQ(a["CLR_FN"], 10);
  EXPECT_EQ(a["CLR_FP"], 0);  // the distractor box is removed
  EXPECT_EQ(a["CLR_Frames"], 12);
  EXPECT_DOUBLE_EQ(a["MOTA"].get<double>(), 0.5);
  const auto& c = j["sequences"]["COMBINED_SEQ"];
  EXPECT_EQ(c["CLR_TP"], 25);
  EXPECT_EQ(c["GT_IDs"], 4);
  EXPECT_DOUBLE_EQ(c["MOTA"].get<double>(), 25.0 / 40.0);
  EXPECT_EQ(j["breakdown"]["COMBINED_SEQ"].size(),
            17u);  // visibility 4, occluder 5, lighting 3, pose 5
  EXPECT_TRUE(fs::exists(csv));
  EXPECT_TRUE(fs::exists(root_ / "out" / "metrics_breakdown.csv"));
  EXPECT_TRUE(fs::exists(root_ / "out" / "timelines" / "seqA_timeline.png"));
  const std::string csv_text = ldt::ReadFile(csv);
  EXPECT_EQ(csv_text.rfind("seq,MOTA,MOTP,", 0), 0u);
}

TEST_F(CliEval, TudCampusFilesWithMot15) {
  const std::string dir = std::string(LDTRACK_TEST_DATA_DIR) + "/oracle/TUD-Campus/";
  const fs::path json = root_ / "m.json";
  const RunResult r = RunLdtrack("eval --gt " + dir + "gt.txt --res " + dir +
                                 "test.txt --benchmark MOT15 --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ldt::ReadFile(json));
  const auto expected = nlohmann::json::parse(ldt::ReadFile(dir + "expected-trackeval.json"));
  // a lone gt.txt is named after its folder
  const auto& seq = j["sequences"]["TUD-Campus"];
  for (const auto& [key, value] : expected.items())
    if (value.is_number()) {
      EXPECT_NEAR(seq[key].get<double>(), value.get<double>(), 1e-9) << key;
    }
}

TEST_F(CliEval, BadInputExitsWithTwoAndNamesFileAndLine) {
  ldt::WriteFileAtomic(root_ / "gt.txt", "1,1,0,0,50,100,1,1,1\n");
  ldt::WriteFileAtomic(root_ / "res.txt", "1,1,0,0,50,100,1\n1,1,3,0,50,100,1\n");
  RunResult r = RunLdtrack("eval --gt " + (root_ / "gt.txt").string() + " --res " +
                           (root_ / "res.txt").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((root_ / "res.txt").string() +
                          ":2: duplicate id 1 in frame 1 (first at line 1)"),
            std::string::npos)
      << r.output;
  ldt::WriteFileAtomic(root_ / "res.txt", "1,1,0,0,50,nan,1\n");
  r = RunLdtrack("eval --gt " + (root_ / "gt.txt").string() + " --res " +
                 (root_ / "res.txt").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("res.txt:1: height is NaN or inf"), std::string::npos) << r.output;
  r = RunLdtrack("eval --gt " + (root_ / "missing").string() + " --res " +
                 (root_ / "res.txt").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
}

TEST_F(CliEval, EmptyResultFileIsValid) {
  ldt::WriteFileAtomic(root_ / "gt.txt", "1,1,0,0,50,100,1,1,1\n2,1,0,0,50,100,1,1,1\n");
  ldt::WriteFileAtomic(root_ / "res.txt", "");
  const fs::path json = root_ / "m.json";
  const RunResult r = RunLdtrack("eval --gt " + (root_ / "gt.txt").string() + " --res " +
                                 (root_ / "res.txt").string() + " --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ldt::ReadFile(json));
  EXPECT_EQ(j["sequences"]["COMBINED_SEQ"]["CLR_FN"], 2);
  EXPECT_DOUBLE_EQ(j["sequences"]["COMBINED_SEQ"]["MOTA"].get<double>(), 0.0);
}

}  // namespace
