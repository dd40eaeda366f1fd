// `ldtrack run` end to end through the binary on a tiny scenario (one camera, 8 frames, 160 x 120):
// the TrackEval layout, the report, several trackers on one call, --data on a generated dataset,
// and the bad-input messages.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/text.h"
#include "tests/common/run_ldtrack.h"
#include "tests/common/temp_dir_test.h"

namespace fs = std::filesystem;

namespace {

using ldt::testing::RunLdtrack;
using ldt::testing::RunResult;

const std::string kScenario =
    std::string(LDTRACK_SOURCE_DIR) + "/tests/scenarios/run/tiny_corridor.yaml";
const std::string kSeq = "tiny_corridor-front";

class CliRun : public ldt::testing::TempDirTest {
 protected:
  CliRun() : TempDirTest("cli_run") {}
};

// every tracker of the report has per-sequence and COMBINED_SEQ metrics with sane values
void ExpectReport(const fs::path& out, const std::vector<std::string>& trackers) {
  const nlohmann::json report = nlohmann::json::parse(ldt::ReadFile(out / "report.json"));
  EXPECT_EQ(report["benchmark"], "MOT17");
  EXPECT_EQ(report["detector"], "sim");
  EXPECT_EQ(report["tracker_names"], trackers);
  for (const std::string& t : trackers) {
    SCOPED_TRACE(t);
    const nlohmann::json& seqs = report["trackers"][t]["sequences"];
    ASSERT_TRUE(seqs.contains(kSeq)) << seqs.dump();
    ASSERT_TRUE(seqs.contains("COMBINED_SEQ"));
    for (const char* s : {"COMBINED_SEQ", kSeq.c_str()}) {
      const nlohmann::json& m = seqs[s];
      for (const char* field :
           {"MOTA", "MOTP", "MOTP*", "IDF1", "HOTA", "IDSW", "CLR_FP", "CLR_FN", "GT_Dets"})
        ASSERT_TRUE(m.contains(field)) << s << " lacks " << field;
      EXPECT_LE(m["MOTA"].get<double>(), 1.0);
      EXPECT_GE(m["HOTA"].get<double>(), 0.0);
      EXPECT_LE(m["HOTA"].get<double>(), 1.0);
      EXPECT_GT(m["GT_Dets"].get<double>(), 0.0) << "the tiny scenario must show people";
    }
    EXPECT_TRUE(fs::exists(out / "trackers" / t / "data" / (kSeq + ".txt")));
  }
  const std::string md = ldt::ReadFile(out / "report.md");
  EXPECT_NE(md.find("| Tracker | HOTA | MOTA | MOTP | MOTP* | IDF1 |"), std::string::npos) << md;
  for (const std::string& t : trackers)
    EXPECT_NE(md.find("| " + t + " |"), std::string::npos) << md;
}

TEST_F(CliRun, OnlineRunWritesTrackEvalLayoutReportAndVideo) {
  const fs::path out = Path("out");
  const RunResult r =
      RunLdtrack("run " + kScenario + " --tracker sort --detector sim -q -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "gt" / kSeq / "gt" / "gt.txt"));
  EXPECT_TRUE(fs::exists(out / "gt" / kSeq / "gt" / "extra.csv"));
  EXPECT_NE(ldt::ReadFile(out / "gt" / kSeq / "seqinfo.ini").find("seqLength=8"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out / "gt" / kSeq / "img1")) << "frames are only kept with --keep-images";
  ExpectReport(out, {"sort"});
  // one overlay video, not empty; nothing partial left behind
  const nlohmann::json report = nlohmann::json::parse(ldt::ReadFile(out / "report.json"));
  const std::string ext = report["video_codec"] == "MJPG" ? ".avi" : ".mp4";
  ASSERT_TRUE(fs::exists(out / "videos" / (kSeq + ext))) << r.output;
  EXPECT_GT(fs::file_size(out / "videos" / (kSeq + ext)), 1000u);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  // result rows are MOTChallenge's: frame,id,l,t,w,h,score,-1,-1,-1
  const std::string rows = ldt::ReadFile(out / "trackers" / "sort" / "data" / (kSeq + ".txt"));
  if (!rows.empty()) {
    EXPECT_NE(rows.substr(0, rows.find('\n')).find(",-1,-1,-1"), std::string::npos) << rows;
  }
}

TEST_F(CliRun, SeveralTrackersRunOnTheSameFrames) {
  const fs::path out = Path("out");
  const RunResult r =
      RunLdtrack("run " + kScenario +
                 " --tracker sort,bytetrack --tracker deepsort --no-video -q -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ExpectReport(out, {"sort", "bytetrack", "deepsort"});
  // every tracker is scored against the same ground truth
  const nlohmann::json report = nlohmann::json::parse(ldt::ReadFile(out / "report.json"));
  const auto gt = report["trackers"]["sort"]["sequences"]["COMBINED_SEQ"]["GT_Dets"];
  EXPECT_EQ(report["trackers"]["bytetrack"]["sequences"]["COMBINED_SEQ"]["GT_Dets"], gt);
  EXPECT_EQ(report["trackers"]["deepsort"]["sequences"]["COMBINED_SEQ"]["GT_Dets"], gt);
  EXPECT_FALSE(fs::exists(out / "videos"));
}

TEST_F(CliRun, DataFolderGivesTheSameGroundTruthAndTracksAsOnline) {
  const fs::path data = Path("data"), online = Path("online"), offline = Path("offline");
  ASSERT_EQ(RunLdtrack("generate " + kScenario + " -q -o " + data.string()).exit_code, 0);
  const RunResult a = RunLdtrack("run " + kScenario +
                                 " --tracker sort,bytetrack --no-video -q -o " + online.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const RunResult b = RunLdtrack("run --data " + data.string() +
                                 " --tracker sort,bytetrack --no-video -q -o " + offline.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const fs::path gt = fs::path("gt") / kSeq / "gt" / "gt.txt";
  EXPECT_EQ(ldt::ReadFile(online / gt), ldt::ReadFile(data / kSeq / "gt" / "gt.txt"));
  EXPECT_EQ(ldt::ReadFile(online / gt), ldt::ReadFile(offline / gt));
  // the sim detector sees the same (rounded) truth with the same seed: identical tracks
  for (const char* t : {"sort", "bytetrack"}) {
    const fs::path res = fs::path("trackers") / t / "data" / (kSeq + ".txt");
    EXPECT_EQ(ldt::ReadFile(online / res), ldt::ReadFile(offline / res)) << t;
  }
  // --frames truncates a dataset: gt and seqinfo.ini say 5 frames
  const fs::path part = Path("part");
  ASSERT_EQ(RunLdtrack("run --data " + data.string() +
                       " --frames 5 --tracker sort --no-video -q -o " + part.string())
                .exit_code,
            0);
  EXPECT_NE(ldt::ReadFile(part / "gt" / kSeq / "seqinfo.ini").find("seqLength=5"),
            std::string::npos);
  const nlohmann::json report = nlohmann::json::parse(ldt::ReadFile(part / "report.json"));
  EXPECT_EQ(report["frames"], 5);
}

TEST_F(CliRun, UnknownTrackerListsValidNames) {
  const RunResult r = RunLdtrack("run " + kScenario + " --tracker kalmanator -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find("unknown tracker 'kalmanator' (valid trackers: sort, deepsort, bytetrack"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(Path("out")));
}

TEST_F(CliRun, UnknownDetectorListsValidNames) {
  const RunResult r =
      RunLdtrack("run " + kScenario + " --tracker sort --detector yolo -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown detector 'yolo' (valid detectors: sim, hog, ldtrack, public)"),
            std::string::npos)
      << r.output;
}

TEST_F(CliRun, MissingOrMalformedDataFolderIsNamed) {
  const std::string missing = Path("no_such_dataset");
  RunResult r = RunLdtrack("run --data " + missing + " --tracker sort -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--data " + missing + ": dataset folder does not exist"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(Path("out"))) << "a failed run leaves no OUT behind";
  // a sequence folder without seqinfo.ini (an unfinished generate run)
  fs::create_directories(root_ / "broken" / "seq-front" / "gt");
  ldt::WriteFileAtomic(root_ / "broken" / "seq-front" / "gt" / "gt.txt",
                       "1,1,10,10,20,40,1,1,1.0\n");
  r = RunLdtrack("run --data " + Path("broken") + " --tracker sort -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find(Path("broken") + "/seq-front: malformed sequence folder: seqinfo.ini missing"),
      std::string::npos)
      << r.output;
  // a malformed gt row names its file and line
  ldt::WriteFileAtomic(root_ / "broken" / "seq-front" / "seqinfo.ini",
                       "[Sequence]\nname=seq-front\nimDir=img1\nframeRate=30\nseqLength=2\nimWidth="
                       "64\nimHeight=48\nimExt=.jpg\n");
  fs::create_directories(root_ / "broken" / "seq-front" / "img1");
  ldt::WriteFileAtomic(root_ / "broken" / "seq-front" / "gt" / "gt.txt",
                       "1,1,10,10,20,40,1,1,1.0\n1,2,x,10,20,40,1,1,1\n");
  r = RunLdtrack("run --data " + Path("broken") + " --tracker sort -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(Path("broken") +
                          "/seq-front/gt/gt.txt:2: malformed row: left 'x' is not a number"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(Path("out")));
}

TEST_F(CliRun, NonEmptyOutputIsRefusedWithoutForce) {
  fs::create_directories(root_ / "out");
  ldt::WriteFileAtomic(root_ / "out" / "keep.txt", "mine\n");
  RunResult r = RunLdtrack("run " + kScenario + " --tracker sort --no-video -q -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(Path("out") + ": output folder is not empty; use --force"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(root_ / "out" / "report.json"));
  // issue 13, case 9: --force replaces an earlier run's outputs: its videos and the partial
  // folder of a run that died are not left beside the new report
  fs::create_directories(root_ / "out" / "videos");
  ldt::WriteFileAtomic(root_ / "out" / "videos" / "old-front.mp4", "old\n");
  fs::create_directories(root_ / "out" / ".partial-2147483647");  // no such process
  r = RunLdtrack("run " + kScenario + " --tracker sort --no-video --force -q -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(root_ / "out" / "report.json"));
  EXPECT_TRUE(fs::exists(root_ / "out" / "keep.txt"));  // not a run's output: the user's
  EXPECT_FALSE(fs::exists(root_ / "out" / "videos"));
  EXPECT_FALSE(fs::exists(root_ / "out" / ".partial-2147483647"));
}

TEST_F(CliRun, InvalidScenarioAndConfigAreReported) {
  ldt::WriteFileAtomic(root_ / "bad.yaml", "name: x\nscene: corridor\nfps: fast\n");
  RunResult r = RunLdtrack("run " + Path("bad.yaml") + " --tracker sort -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:3: fps"), std::string::npos) << r.output;
  ldt::WriteFileAtomic(root_ / "tune.yaml", "sort: {max_agee: 2}\n");
  r = RunLdtrack("run " + kScenario + " --tracker sort --config " + Path("tune.yaml") + " -o " +
                 Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sort.max_agee: unknown key"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(Path("out")));
}

}  // namespace

// issue 13, case 5: images that disagree with seqinfo.ini gave an empty video, exit 0; a truncated
// JPEG passed with only libjpeg's unnamed warning
TEST_F(CliRun, DatasetImagesMustMatchSeqinfoAndBeComplete) {
  const fs::path data = Path("data");
  ASSERT_EQ(RunLdtrack("generate " + kScenario + " --frames 3 -q -o " + data.string()).exit_code,
            0);
  const fs::path seqinfo = data / kSeq / "seqinfo.ini";
  const std::string info = ldt::ReadFile(seqinfo);
  std::string wrong = info;
  const size_t w = wrong.find("imWidth=");
  wrong.replace(w, wrong.find('\n', w) - w, "imWidth=1280");
  ldt::WriteFileAtomic(seqinfo, wrong);
  RunResult r = RunLdtrack("run --data " + data.string() + " --tracker sort -q -o " + Path("o1"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("000001.jpg: the image is "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("seqinfo.ini says imWidth=1280"), std::string::npos) << r.output;
  ldt::WriteFileAtomic(seqinfo, info);
  const fs::path jpg = data / kSeq / "img1" / "000002.jpg";
  const std::string bytes = ldt::ReadFile(jpg);
  ldt::WriteFileAtomic(jpg, bytes.substr(0, bytes.size() / 2));
  r = RunLdtrack("run --data " + data.string() + " --tracker sort -q -o " + Path("o2"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(jpg.string() + ": truncated JPEG (no end-of-image marker)"),
            std::string::npos)
      << r.output;
}

// issue 13, unclear messages: an error in a dataset's gt.txt found while scoring named the copy in
// OUT/.partial-<pid>/ (with the copy's line numbers)
TEST_F(CliRun, ScoringErrorsNameTheUsersGroundTruthFileAndLine) {
  const fs::path data = Path("data");
  ASSERT_EQ(RunLdtrack("generate " + kScenario + " --frames 3 -q -o " + data.string()).exit_code,
            0);
  const fs::path gt = data / kSeq / "gt" / "gt.txt";
  std::vector<std::string> lines = ldt::Split(ldt::ReadFile(gt), '\n');
  if (lines.back().empty()) lines.pop_back();
  ASSERT_EQ(lines.back().rfind("3,", 0), 0u);  // a row of frame 3, dropped by --frames 2 ...
  lines.insert(lines.begin(), lines.back());   // ... moved to line 1
  lines.pop_back();
  std::vector<std::string> f = ldt::Split(lines[2], ',');  // line 3: a frame-1 row
  f[7] = "99";                                             // not a MOTChallenge class
  lines[2] = ldt::Join(f, ",");
  ldt::WriteFileAtomic(gt, ldt::Join(lines, "\n") + "\n");
  const RunResult r = RunLdtrack("run --data " + data.string() +
                                 " --frames 2 --tracker sort --no-video -q -o " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(gt.string() + ":3: gt class 99 is not a MOTChallenge class"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find(".partial-"), std::string::npos) << r.output;
}

// issue 13: a negative seed wrapped to 2^64 - 1; a filesystem error was an "internal error", rc 3
TEST_F(CliRun, NegativeSeedAndUnwritableOutputAreUserErrors) {
  RunResult r = RunLdtrack("generate --seed -1 --frames 1 -q -o " + Path("g"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--seed: a seed is a whole number >= 0, got -1"), std::string::npos)
      << r.output;
  ldt::WriteFileAtomic(Path("afile"), std::string("x"));
  r = RunLdtrack("generate --frames 1 -q -o " + Path("afile") + "/sub");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: '" + Path("afile") + "/sub': cannot create directories"),
            std::string::npos)
      << r.output;
}

TEST_F(CliRun, DatasetWithoutImageAppearanceColumnsFallsBackWithANote) {
  const fs::path data = Path("data"), out = Path("out");
  ASSERT_EQ(RunLdtrack("generate " + kScenario + " -q -o " + data.string()).exit_code, 0);
  // what the final image shows of each person is in extra.csv, by name
  const fs::path extra = data / kSeq / "gt" / "extra.csv";
  const std::string text = ldt::ReadFile(extra);
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_NE(header.find(",luminance,background_luminance,contrast,noise"), std::string::npos)
      << header;
  // a dataset written before those columns: drop them (the last four of every row)
  std::string old;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    for (int k = 0; k < 4 && !line.empty(); ++k) line = line.substr(0, line.rfind(','));
    if (!line.empty()) old += line + "\n";
    start = end + 1;
  }
  ldt::WriteFileAtomic(extra, old);
  const RunResult r = RunLdtrack("run --data " + data.string() +
                                 " --tracker sort --no-video -q -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("note: " + extra.string() + " has no column 'luminance'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("the sim detector uses the frame lighting level"), std::string::npos)
      << r.output;
}
