// `ldtrack run --data DIR --detector public` on MOTChallenge folders: SORT and ByteTrack reproduce
// the reference implementations (abewley/sort's sort.py, the official ByteTrack) row by row on
// the goldens in tests/data/peer (see its README), the scores equal `ldtrack eval` on the written
// files, and folders without images or ground truth are tracked and say what they lack.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/text.h"
#include "tests/common/run_ldtrack.h"
#include "tests/common/temp_dir_test.h"

namespace fs = std::filesystem;

namespace {

using ldt::testing::RunLdtrack;
using ldt::testing::RunResult;

const fs::path kPeer = fs::path(LDTRACK_SOURCE_DIR) / "tests" / "data" / "peer";
const std::vector<std::string> kMot15 = {"ADL-Rundle-6", "ETH-Bahnhof", "KITTI-13",
                                         "PETS09-S2L1",  "TUD-Campus",  "Venice-2"};

class PublicDetections : public ldt::testing::TempDirTest {
 protected:
  PublicDetections() : TempDirTest("public") {}
};

// (frame, id) -> box (left, top, width, height) of a MOTChallenge result file
using Rows = std::map<std::pair<int, int>, std::array<double, 4>>;

Rows ReadRows(const fs::path& path) {
  Rows rows;
  std::istringstream in(ldt::ReadFile(path));
  std::string line;
  while (std::getline(in, line)) {
    if (ldt::Trim(line).empty()) continue;
    const std::vector<std::string> f = ldt::Split(line, ',');
    EXPECT_GE(f.size(), 6u) << path << ": " << line;
    if (f.size() < 6) continue;
    const std::pair<int, int> key{std::stoi(f[0]), std::stoi(f[1])};
    EXPECT_EQ(rows.count(key), 0u) << path << ": repeated row " << line;
    rows[key] = {std::stod(f[2]), std::stod(f[3]), std::stod(f[4]), std::stod(f[5])};
  }
  return rows;
}

// the golden's rule: the same set of (frame, id) rows, boxes within 0.01 px
void ExpectSameRows(const fs::path& expected_file, const fs::path& actual_file) {
  SCOPED_TRACE(actual_file.string() + " against " + expected_file.string());
  const Rows expected = ReadRows(expected_file), actual = ReadRows(actual_file);
  ASSERT_FALSE(expected.empty());
  int missing = 0, extra = 0, moved = 0;
  std::string first;
  for (const auto& [key, box] : expected) {
    const auto it = actual.find(key);
    if (it == actual.end()) {
      if (missing++ == 0 && first.empty())
        first = "missing frame " + std::to_string(key.first) + " id " + std::to_string(key.second);
      continue;
    }
    for (int k = 0; k < 4; ++k)
      if (std::fabs(it->second[k] - box[k]) > 0.01) {
        if (moved++ == 0 && first.empty())
          first = "box differs at frame " + std::to_string(key.first) + " id " +
                  std::to_string(key.second);
        break;
      }
  }
  for (const auto& [key, box] : actual)
    if (!expected.count(key) && extra++ == 0 && first.empty())
      first = "extra frame " + std::to_string(key.first) + " id " + std::to_string(key.second);
  EXPECT_EQ(missing + extra + moved, 0)
      << missing << " missing, " << extra << " extra, " << moved << " moved rows of "
      << expected.size() << "; first: " << first;
}

TEST_F(PublicDetections, SortAndByteTrackEqualTheReferencesOnMot15) {
  const fs::path out = root_ / "out";
  const RunResult r = RunLdtrack(
      "run --data " + (kPeer / "mot15").string() +
      " --detector public --tracker sort,bytetrack --benchmark MOT15 -q -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string& seq : kMot15) {
    ExpectSameRows(kPeer / "mot15" / seq / "expected" / "sort.txt",
                   out / "trackers" / "sort" / "data" / (seq + ".txt"));
    ExpectSameRows(kPeer / "mot15" / seq / "expected" / "bytetrack_mot17.txt",
                   out / "trackers" / "bytetrack" / "data" / (seq + ".txt"));
  }
  // only TUD-Campus has ground truth here: the others are tracked, written and named as unscored
  const nlohmann::json report = nlohmann::json::parse(ldt::ReadFile(out / "report.json"));
  EXPECT_EQ(report["detector"], "public");
  EXPECT_EQ(report["unscored_sequences"].size(), 5u) << report["unscored_sequences"].dump();
  EXPECT_NE(ldt::ReadFile(out / "report.md").find("not scored (no gt/gt.txt): ADL-Rundle-6"),
            std::string::npos);
  EXPECT_NE(r.output.find("no overlay videos"), std::string::npos)
      << "no img1/: the run says why there is no video";
  EXPECT_FALSE(fs::exists(out / "videos"));
}

TEST_F(PublicDetections, ByteTrackEqualsTheReferenceOnThePalaceCrowdInBothModes) {
  const fs::path mot17 = root_ / "mot17", mot20 = root_ / "mot20";
  RunResult r = RunLdtrack("run --data " + (kPeer / "palace").string() +
                           " --detector public --tracker bytetrack -q -o " + mot17.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ExpectSameRows(kPeer / "palace" / "expected" / "bytetrack_mot17.txt",
                 mot17 / "trackers" / "bytetrack" / "data" / "palace.txt");
  r = RunLdtrack("run --data " + (kPeer / "palace").string() +
                 " --detector public --tracker bytetrack --config " +
                 (kPeer / "palace" / "bytetrack_mot20.yaml").string() + " -q -o " + mot20.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ExpectSameRows(kPeer / "palace" / "expected" / "bytetrack_mot20.txt",
                 mot20 / "trackers" / "bytetrack" / "data" / "palace.txt");
}

TEST_F(PublicDetections, RunScoresEqualEvalOnTheWrittenFiles) {
  const fs::path out = root_ / "out";
  const RunResult r = RunLdtrack(
      "run --data " + (kPeer / "mot15" / "TUD-Campus").string() +
      " --detector public --tracker sort,bytetrack --benchmark MOT15 -q -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json report = nlohmann::json::parse(ldt::ReadFile(out / "report.json"));
  EXPECT_EQ(report["benchmark"], "MOT15");
  for (const std::string t : {"sort", "bytetrack"}) {
    SCOPED_TRACE(t);
    const fs::path json = root_ / (t + ".json");
    const RunResult e =
        RunLdtrack("eval --gt " + (kPeer / "mot15" / "TUD-Campus" / "gt" / "gt.txt").string() +
                   " --res " + (out / "trackers" / t / "data" / "TUD-Campus.txt").string() +
                   " --benchmark MOT15 --json " + json.string());
    ASSERT_EQ(e.exit_code, 0) << e.output;
    const nlohmann::json eval =
        nlohmann::json::parse(ldt::ReadFile(json))["sequences"]["TUD-Campus"];
    const nlohmann::json run = report["trackers"][t]["sequences"]["TUD-Campus"];
    for (const char* m : {"MOTA", "IDF1", "HOTA", "IDSW", "CLR_FP", "CLR_FN"})
      EXPECT_DOUBLE_EQ(run[m].get<double>(), eval[m].get<double>()) << m;
    EXPECT_GT(run["MOTA"].get<double>(), 0.4) << "real detections, a real tracker";
  }
}

TEST_F(PublicDetections, MinScoreDropsDetections) {
  const fs::path all = root_ / "all", high = root_ / "high";
  const std::string data = (kPeer / "palace").string();
  ASSERT_EQ(
      RunLdtrack("run --data " + data + " --detector public --tracker sort -q -o " + all.string())
          .exit_code,
      0);
  ASSERT_EQ(RunLdtrack("run --data " + data +
                       " --detector public --min-score 0.6 --tracker sort -q -o " + high.string())
                .exit_code,
            0);
  EXPECT_LT(ReadRows(high / "trackers" / "sort" / "data" / "palace.txt").size(),
            ReadRows(all / "trackers" / "sort" / "data" / "palace.txt").size());
  const RunResult r = RunLdtrack(
      "run --data " + data + " --detector public --min-score 2 --tracker sort -q -o " + Path("x"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--min-score must be in [0, 1]"), std::string::npos) << r.output;
}

TEST_F(PublicDetections, MissingInputsAreNamed) {
  // a sequence with seqinfo.ini only
  const fs::path seq = root_ / "split" / "seq-01";
  fs::create_directories(seq);
  ldt::WriteFileAtomic(seq / "seqinfo.ini",
                       "[Sequence]\nname=seq-01\nimDir=img1\nframeRate=30\nseqLength=3\nimWidth="
                       "64\nimHeight=48\nimExt=.jpg\n");
  const std::string data = (root_ / "split").string();
  RunResult r =
      RunLdtrack("run --data " + data + " --detector public --tracker sort -q -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find((seq / "det" / "det.txt").string() + ": missing (--detector public reads it)"),
      std::string::npos)
      << r.output;
  r = RunLdtrack("run --data " + data + " --detector sim --tracker sort -q -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((seq / "gt" / "gt.txt").string() + ": missing (--detector sim"),
            std::string::npos)
      << r.output;
  // a bad det row names file, line and field
  fs::create_directories(seq / "det");
  ldt::WriteFileAtomic(seq / "det" / "det.txt", "1,-1,1,2,10,20,0.9\n2,-1,1,2,ten,20,0.9\n");
  r = RunLdtrack("run --data " + data + " --detector public --tracker sort -q -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((seq / "det" / "det.txt").string() +
                          ":2: malformed row: width 'ten' is not a number"),
            std::string::npos)
      << r.output;
  // trackers that read images say so
  ldt::WriteFileAtomic(seq / "det" / "det.txt", "1,-1,1,2,10,20,0.9\n");
  r = RunLdtrack("run --data " + data + " --detector public --tracker deepsort -q -o " +
                 Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find(seq.string() + ": no image folder (img1/): tracker deepsort reads the images"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(Path("out")));
  // the public detector needs a dataset
  r = RunLdtrack("run --detector public --tracker sort -q -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--detector public reads each sequence's det/det.txt: give --data DIR"),
            std::string::npos)
      << r.output;
  // without any ground truth the tracks are written and nothing is scored
  r = RunLdtrack("run --data " + data + " --detector public --tracker sort -q -o " + Path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(root_ / "out" / "trackers" / "sort" / "data" / "seq-01.txt"));
  EXPECT_NE(ldt::ReadFile(root_ / "out" / "report.md").find("nothing is scored"),
            std::string::npos);
}

}  // namespace

namespace {

TEST_F(PublicDetections, TuneOnRealDataScoresLikeRun) {
  const std::string seq = (kPeer / "mot15" / "TUD-Campus").string();
  const RunResult t =
      RunLdtrack("tune --data " + seq +
                 " --detector public --tracker bytetrack --grid track_thresh=0.5,0.6 "
                 "--benchmark MOT15 -q -o " +
                 Path("tune"));
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_TRUE(fs::exists(root_ / "tune" / "best.yaml"));
  const RunResult r =
      RunLdtrack("run --data " + seq +
                 " --detector public --tracker bytetrack --benchmark MOT15 -q -o " + Path("run"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double run_mota = nlohmann::json::parse(ldt::ReadFile(
      root_ / "run" / "report.json"))["trackers"]["bytetrack"]["sequences"]["COMBINED_SEQ"]["MOTA"]
                              .get<double>();
  // tune.csv: the grid point with track_thresh 0.5 (the default) scores as the run does
  std::istringstream csv(ldt::ReadFile(root_ / "tune" / "tune.csv"));
  std::string header, line;
  std::getline(csv, header);
  const std::vector<std::string> columns = ldt::Split(header, ',');
  const size_t mota = std::find(columns.begin(), columns.end(), "MOTA") - columns.begin();
  const size_t thresh = std::find(columns.begin(), columns.end(), "track_thresh") - columns.begin();
  ASSERT_LT(mota, columns.size()) << header;
  ASSERT_LT(thresh, columns.size()) << header;
  bool found = false;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = ldt::Split(line, ',');
    if (f.size() == columns.size() && std::stod(f[thresh]) == 0.5) {
      EXPECT_NEAR(std::stod(f[mota]), run_mota, 1e-6) << line;
      found = true;
    }
  }
  EXPECT_TRUE(found) << ldt::ReadFile(root_ / "tune" / "tune.csv");
  // scenario files and --data together are refused; tune needs ground truth
  const RunResult both = RunLdtrack("tune tests/x.yaml --data " + seq +
                                    " --tracker sort --grid max_age=1,2 -o " + Path("x"));
  EXPECT_EQ(both.exit_code, 2) << both.output;
  EXPECT_NE(both.output.find("give either SCENARIO files or --data DIR, not both"),
            std::string::npos)
      << both.output;
  const RunResult no_gt =
      RunLdtrack("tune --data " + (kPeer / "palace").string() +
                 " --detector public --tracker sort --grid max_age=1,2 -q -o " + Path("y"));
  EXPECT_EQ(no_gt.exit_code, 2) << no_gt.output;
  EXPECT_NE(no_gt.output.find("gt/gt.txt: missing (tune scores every sequence)"), std::string::npos)
      << no_gt.output;
}

}  // namespace
