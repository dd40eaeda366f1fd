// Reading MOTChallenge files: accepted layouts and the error messages for bad input.
#include "scenarios/metrics/mot_file.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "scenarios/metrics/seqinfo.h"

namespace ldt::metrics {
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
  const MotFile gt10 = ParseMotText("1,1,399,182,121,229,1,-1,-1,-1\n", "gt.txt", MotFileKind::kGroundTruth);
  EXPECT_EQ(gt10.rows[0].object_class, -1);
  const MotFile res6 = ParseMotText("3, 4, 1.5, 2.5, 10, 20\n\n2,4,1,1,1,1,\n", "r.txt", MotFileKind::kResult);
  ASSERT_EQ(res6.rows.size(), 2u);
  EXPECT_EQ(res6.rows[0].frame, 3);
  EXPECT_EQ(res6.rows[0].object_class, 1);
  EXPECT_DOUBLE_EQ(res6.rows[0].box.left, 1.5);
  EXPECT_EQ(res6.rows[1].line, 3);
  EXPECT_EQ(res6.max_frame, 3);
  const MotFile spaces = ParseMotText("1 2 3 4 5 6 0.9 -1 -1 -1\n", "r.txt", MotFileKind::kResult);
  EXPECT_DOUBLE_EQ(spaces.rows[0].conf, 0.9);
}

TEST(MotFile, EmptyFileIsValid) {
  EXPECT_TRUE(ParseMotText("", "r.txt", MotFileKind::kResult).rows.empty());
  EXPECT_TRUE(ParseMotText("\n\n", "r.txt", MotFileKind::kResult).rows.empty());
}

TEST(MotFile, ErrorsNameFileLineAndReason) {
  EXPECT_EQ(ErrorOf("1,1,0,0,5,5,1\n1,2,0,0,5\n"),
            "res.txt:2: malformed row: 5 columns, expected 6 to 10 (frame,id,left,top,width,height[,conf[,x,y,z]])");
  EXPECT_EQ(ErrorOf("1,1,0,0,5,5,1\n", MotFileKind::kGroundTruth),
            "res.txt:1: malformed row: 7 columns, expected 8 to 10 "
            "(frame,id,left,top,width,height,conf,class[,visibility[,z]])");
  EXPECT_EQ(ErrorOf("1,1,0,abc,5,5\n"), "res.txt:1: malformed row: top 'abc' is not a number");
  EXPECT_EQ(ErrorOf("1,1,0,0,5,5\n2,3,0,0,5,5\n2,3,9,9,5,5\n"), "res.txt:3: duplicate id 3 in frame 2 (first at line 2)");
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
      "[Sequence]\nname=MOT17-02\nimDir=img1\nframeRate=30\nseqLength=600\nimWidth=1920\nimHeight=1080\n", "s.ini");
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

}  // namespace
}  // namespace ldt::metrics
