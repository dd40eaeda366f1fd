// The MOTChallenge formats, every rule in one place: rows (accepted layouts, error messages),
// seqinfo.ini, sequence folders and the writer.
#include "motchallenge/mot_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "motchallenge/mot_writer.h"
#include "motchallenge/seqinfo.h"
#include "motchallenge/sequence_folders.h"

namespace ldt::mot {
namespace {

std::string ErrorOf(const std::string& text, MotFileKind kind = MotFileKind::kResult) {
  try {
    ParseMotText(text, "res.txt", kind);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MotFile, ReadsGroundTruthAndResultLayouts) {
  // test bed gt: 9 columns; MOT15 gt: 10 columns; results: 6 to 10 columns, spaces allowed
  const MotFile gt9 = ParseMotText("1,1,10,20,30,40,1,1,0.75\n1,2,5,5,5,5,0,8,0.1\n", "gt.txt",
                                   MotFileKind::kGroundTruth);
  ASSERT_EQ(gt9.rows.size(), 2u);
  EXPECT_EQ(gt9.rows[1].object_class, 8);
  EXPECT_DOUBLE_EQ(gt9.rows[1].conf, 0.0);
  EXPECT_DOUBLE_EQ(gt9.rows[0].visibility, 0.75);
  const MotFile gt10 =
      ParseMotText("1,1,399,182,121,229,1,-1,-1,-1\n", "gt.txt", MotFileKind::kGroundTruth);
  EXPECT_EQ(gt10.rows[0].object_class, -1);
  const MotFile res6 =
      ParseMotText("3, 4, 1.5, 2.5, 10, 20\n\n2,4,1,1,1,1,\n", "r.txt", MotFileKind::kResult);
  ASSERT_EQ(res6.rows.size(), 2u);
  EXPECT_EQ(res6.rows[0].frame, 3);
  EXPECT_EQ(res6.rows[0].object_class, 1);
  EXPECT_DOUBLE_EQ(res6.rows[0].box.left, 1.5);
  EXPECT_EQ(res6.rows[1].line, 3);
  EXPECT_EQ(res6.max_frame, 3);
  const MotFile spaces = ParseMotText("1 2 3 4 5 6 0.9 -1 -1 -1\n", "r.txt", MotFileKind::kResult);
  EXPECT_DOUBLE_EQ(spaces.rows[0].conf, 0.9);
}

// issue 13 (unclear messages): a UTF-8 byte order mark gave "frame '1' is not a number"
TEST(MotFile, Utf8ByteOrderMarkIsSkipped) {
  const MotFile f = ParseMotText(
      "\xEF\xBB\xBF"
      "1,2,10,20,30,40,1,-1,-1,-1\n",
      "r.txt", MotFileKind::kResult);
  ASSERT_EQ(f.rows.size(), 1u);
  EXPECT_EQ(f.rows[0].frame, 1);
  EXPECT_EQ(ParseSeqInfo("\xEF\xBB\xBF[Sequence]\nseqLength=7\n", "s.ini").seq_length, 7);
}

// found by tests/fuzz/mot_text_fuzzer: a class beyond int was an undefined cast
TEST(MotFile, ClassBeyondIntIsAnError) {
  EXPECT_EQ(ErrorOf("1,1,0,0,5,5,1,444444444444,1\n", MotFileKind::kGroundTruth),
            "res.txt:1: class 444444444444 is not a class number");
  EXPECT_EQ(ParseMotText("1,1,0,0,5,5,1,7.9,1\n", "g.txt", MotFileKind::kGroundTruth)
                .rows[0]
                .object_class,
            7);
}

// Issue 13 case 6: an unsorted file with a frame near the 1e8 limit (the duplicate-id check sized
// an array by the largest frame), and a NUL byte (junk) in a row
TEST(MotFile, SparseUnsortedFramesAndJunk) {
  EXPECT_EQ(ErrorOf("100000000,1,0,0,5,5\n1,1,0,0,5,5\n100000000,1,3,3,5,5\n"),
            "res.txt:3: duplicate id 1 in frame 100000000 (first at line 1)");
  EXPECT_EQ(
      ParseMotText("100000000,1,0,0,5,5\n1,1,0,0,5,5\n", "r.txt", MotFileKind::kResult).max_frame,
      100000000);
  EXPECT_EQ(ErrorOf(std::string("1,1,0,0,5,5\n1,2,0,0,5,5\0\n", 25)),
            "res.txt:2: a NUL byte: not a text file");
}

TEST(MotFile, EmptyFileIsValid) {
  EXPECT_TRUE(ParseMotText("", "r.txt", MotFileKind::kResult).rows.empty());
  EXPECT_TRUE(ParseMotText("\n\n", "r.txt", MotFileKind::kResult).rows.empty());
}

TEST(MotFile, ErrorsNameFileLineAndReason) {
  EXPECT_EQ(ErrorOf("1,1,0,0,5,5,1\n1,2,0,0,5\n"),
            "res.txt:2: malformed row: 5 columns, expected 6 to 10 "
            "(frame,id,left,top,width,height[,conf[,x,y,z]])");
  EXPECT_EQ(ErrorOf("1,1,0,0,5,5,1\n", MotFileKind::kGroundTruth),
            "res.txt:1: malformed row: 7 columns, expected 8 to 10 "
            "(frame,id,left,top,width,height,conf,class[,visibility[,z]])");
  EXPECT_EQ(ErrorOf("1,1,0,abc,5,5\n"), "res.txt:1: malformed row: top 'abc' is not a number");
  EXPECT_EQ(ErrorOf("1,1,0,0,5,5\n2,3,0,0,5,5\n2,3,9,9,5,5\n"),
            "res.txt:3: duplicate id 3 in frame 2 (first at line 2)");
  EXPECT_EQ(ErrorOf("0,1,0,0,5,5\n"), "res.txt:1: frame 0 is below 1 (frames are 1-based)");
  EXPECT_EQ(ErrorOf("-3,1,0,0,5,5\n"), "res.txt:1: frame -3 is below 1 (frames are 1-based)");
  EXPECT_EQ(ErrorOf("1,1,0,0,-5,5\n"), "res.txt:1: negative width -5");
  EXPECT_EQ(ErrorOf("1,1,0,0,5,-0.5\n"), "res.txt:1: negative height -0.5");
  EXPECT_EQ(ErrorOf("1,1,nan,0,5,5\n"), "res.txt:1: left is NaN or inf");
  EXPECT_EQ(ErrorOf("1,1,0,0,inf,5\n"), "res.txt:1: width is NaN or inf");
  EXPECT_EQ(ErrorOf("1,1,0,0,5,5,-inf\n"), "res.txt:1: conf is NaN or inf");
  EXPECT_EQ(ErrorOf("1.5,1,0,0,5,5\n"), "res.txt:1: frame '1.5' is not an integer");
  EXPECT_EQ(ErrorOf("1,2.25,0,0,5,5\n"), "res.txt:1: id '2.25' is not an integer");
}

TEST(MotFile, ReadFileNamesThePath) {
  try {
    ReadMotFile("/nonexistent/dir/gt.txt", MotFileKind::kGroundTruth);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/gt.txt"), std::string::npos) << e.what();
  }
}

TEST(SeqInfo, ParsesSequenceSection) {
  const SeqInfo info = ParseSeqInfo(
      "[Sequence]\nname=MOT17-02\nimDir=img1\nframeRate=30\nseqLength=600\nimWidth=1920\nimHeight="
      "1080\n",
      "s.ini");
  EXPECT_EQ(info.name, "MOT17-02");
  EXPECT_EQ(info.seq_length, 600);
  EXPECT_DOUBLE_EQ(info.frame_rate, 30);
  EXPECT_EQ(info.image_width, 1920);
  try {
    ParseSeqInfo("[Sequence]\nseqLength=zero\n", "s.ini");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.ini:2: seqLength 'zero' is not a positive integer");
  }
  try {
    ParseSeqInfo("[Other]\nseqLength=5\n", "s.ini");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.ini: no seqLength in a [Sequence] section");
  }
}

std::string SeqInfoError(const std::string& text) {
  try {
    ParseSeqInfo(text, "s.ini");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SeqInfo, EveryPresentValueMustBeValidAndErrorsNameFileLineAndKey) {
  EXPECT_EQ(SeqInfoError("[Sequence]\nseqLength=5\nimWidth=0\n"),
            "s.ini:3: imWidth '0' is not a positive integer");
  EXPECT_EQ(SeqInfoError("[Sequence]\nseqLength=5\nimHeight=tall\n"),
            "s.ini:3: imHeight 'tall' is not a positive integer");
  EXPECT_EQ(SeqInfoError("[Sequence]\nframeRate=-30\nseqLength=5\n"),
            "s.ini:2: frameRate '-30' is not a positive number");
  EXPECT_EQ(SeqInfoError("[Sequence]\nseqLength=5\nimDir=\n"), "s.ini:3: imDir is empty");
  // absent optional keys: defaults, and the Require accessors name the key a command needs
  const SeqInfo info = ParseSeqInfo("[Sequence]\nseqLength=5\n", "s.ini");
  EXPECT_EQ(info.image_dir, "img1");
  EXPECT_EQ(info.image_ext, ".jpg");
  try {
    info.RequireWidth();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.ini: imWidth missing");
  }
  EXPECT_THROW(info.RequireFrameRate(), InputError);
  EXPECT_THROW(ReadSeqInfo("/nonexistent/seqinfo.ini"), InputError);
}

TEST(SeqInfo, FormatReadsBackTheSameValues) {
  SeqInfo info;
  info.name = "corridor-front";
  info.frame_rate = 12.5;
  info.seq_length = 150;
  info.image_width = 640;
  info.image_height = 480;
  const std::string text = FormatSeqInfo(info);
  EXPECT_EQ(text,
            "[Sequence]\nname=corridor-front\nimDir=img1\nframeRate=12.5\nseqLength=150\n"
            "imWidth=640\nimHeight=480\nimExt=.jpg\n");
  const SeqInfo back = ParseSeqInfo(text, "s.ini");
  EXPECT_EQ(back.name, info.name);
  EXPECT_EQ(back.seq_length, 150);
  EXPECT_DOUBLE_EQ(back.frame_rate, 12.5);
  EXPECT_EQ(back.RequireHeight(), 480);
}

TEST(SequenceFolders, OneSequenceOrAFolderOfSequencesSorted) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("mot_folders_" + std::to_string(::getpid()));
  fs::remove_all(root);
  for (const char* seq : {"b-seq", "a-seq"}) {
    fs::create_directories(root / seq / "gt");
    std::ofstream(GroundTruthPath(root / seq)) << "";
  }
  fs::create_directories(root / "not-a-sequence");
  const auto found = FindSequenceFolders(root, {"gt/gt.txt"});
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].filename(), "a-seq");
  EXPECT_EQ(FindSequenceFolders(root / "b-seq", {"gt/gt.txt"}),
            std::vector<fs::path>{root / "b-seq"});
  EXPECT_EQ(FindSequenceFolders(root, {"seqinfo.ini", "gt"}).size(), 2u);
  try {
    FindSequenceFolders(root / "not-a-sequence", {"gt/gt.txt"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (root / "not-a-sequence").string() +
                                         ": no MOTChallenge sequence (<seq>/gt/gt.txt) found");
  }
  EXPECT_THROW(FindSequenceFolders(root / "missing", {"gt/gt.txt"}), InputError);
  fs::remove_all(root);
}

TEST(MotWriter, RowsUseThePrintPrecisionAndReadBack) {
  std::string res;
  AppendResultRow(&res, 3, 7, tracker::Box{10.006, 20.5, 30.25, 60.124}, 0.87654);
  EXPECT_EQ(res, "3,7,10.01,20.50,30.25,60.12,0.8765,-1,-1,-1\n");
  std::string gt;
  AppendGroundTruthRow(&gt, 1, 2, tracker::Box{1, 2, 3, 4}, GroundTruthClass(0.05, 0.1), 0.05);
  AppendGroundTruthRow(&gt, 1, 3, tracker::Box{1, 2, 3, 4}, GroundTruthClass(0.5, 0.1), 0.5);
  EXPECT_EQ(gt, "1,2,1.00,2.00,3.00,4.00,0,8,0.0500\n1,3,1.00,2.00,3.00,4.00,1,1,0.5000\n");
  const MotFile file = ParseMotText(gt, "gt.txt", MotFileKind::kGroundTruth);
  EXPECT_EQ(file.rows[0].object_class, kDistractorClass);
  EXPECT_DOUBLE_EQ(file.rows[0].conf, 0.0);
  EXPECT_DOUBLE_EQ(RoundAsWritten(0.123456, 4), 0.1235);
}

TEST(MotFile, FastNumbersEqualStrtod) {
  // plain decimals take the exact fast path; exponents and long mantissas take from_chars
  for (const char* text : {"0.1", "-12.375", "1920.00", "0.000001", "123456789012345", "1e3",
                           "2.5E-2", "+4.5", "1234567890.1234567", "-0", ".5", "5."}) {
    const std::string row = std::string("1,1,") + text + ",0,1,1\n";
    const MotFile f = ParseMotText(row, "r.txt", MotFileKind::kResult);
    EXPECT_EQ(f.rows[0].box.left, std::strtod(text, nullptr)) << text;
  }
}

}  // namespace
}  // namespace ldt::mot
