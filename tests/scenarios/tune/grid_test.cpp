// --grid parsing and checking: lists, ranges, and errors naming the bad argument.
#include <cstdint>

#include <gtest/gtest.h>

#include "common/error.h"
#include "scenarios/tune/grid.h"

namespace ldt::scenarios {
namespace {

std::string GridError(const std::string& arg) {
  try {
    ParseGridArg(arg);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string CheckError(const std::string& tracker, const std::vector<std::string>& args) {
  std::vector<GridAxis> axes;
  for (const auto& a : args) axes.push_back(ParseGridArg(a));
  try {
    CheckGrid(tracker, axes, RunConfig{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GridTest, ListsAndInclusiveRanges) {
  EXPECT_EQ(ParseGridArg("n_reid=0,5,10,20,40").values,
            (std::vector<std::string>{"0", "5", "10", "20", "40"}));
  const GridAxis r = ParseGridArg("sigma_cls=0.3:0.6:0.05");
  EXPECT_EQ(r.name, "sigma_cls");
  EXPECT_EQ(r.values,
            (std::vector<std::string>{"0.30", "0.35", "0.40", "0.45", "0.50", "0.55", "0.60"}));
  EXPECT_EQ(ParseGridArg("max_age=1:30:10").values, (std::vector<std::string>{"1", "11", "21"}));
}

TEST(GridTest, SyntaxErrorsNameTheArgument) {
  EXPECT_EQ(GridError("n_reid"), "--grid n_reid: expected NAME=V1,V2,... or NAME=START:STOP:STEP");
  EXPECT_EQ(GridError("=1,2"), "--grid =1,2: the parameter name before '=' is empty");
  EXPECT_EQ(GridError("n_reid="), "--grid n_reid=: no values after '='");
  EXPECT_EQ(GridError("n_reid=1,,2"), "--grid n_reid=1,,2: empty value in the list");
  EXPECT_EQ(GridError("n_reid=1,x"), "--grid n_reid=1,x: \"x\" is not a number");
  EXPECT_EQ(GridError("sigma_cls=0.3:0.6"),
            "--grid sigma_cls=0.3:0.6: a range is START:STOP:STEP, got \"0.3:0.6\"");
  EXPECT_EQ(GridError("sigma_cls=0.3:0.6:0"),
            "--grid sigma_cls=0.3:0.6:0: STEP must be > 0, got 0");
  EXPECT_EQ(GridError("sigma_cls=0.6:0.3:0.1"),
            "--grid sigma_cls=0.6:0.3:0.1: STOP must be >= START, got 0.6:0.3");
  EXPECT_EQ(GridError("n_reid=5,5"), "--grid n_reid=5,5: value 5 is given twice");
  // issue 13, case 13: a newline in the name was written into the point's YAML and tune.csv
  EXPECT_EQ(GridError("max_age\nmin_hits=1,2"),
            "--grid max_age\nmin_hits=1,2: the parameter name may hold only letters, digits and "
            "'_'");
  EXPECT_EQ(GridError("max_age: 3=1,2"),
            "--grid max_age: 3=1,2: the parameter name may hold only letters, digits and '_'");
}

// issue 13, case 13: 10,000 x 200 points were accepted and ran for hours
TEST(GridTest, GridsOfMoreThanTenThousandPointsAreRefused) {
  EXPECT_EQ(CheckError("sort", {"max_age=1:10000:1", "min_hits=1:200:1"}),
            "the grid has 10000 x 200 points, more than 10000 in one tune (each point tracks every "
            "scenario): use fewer values");
  EXPECT_EQ(CheckError("sort", {"max_age=1:100:1", "min_hits=1:100:1"}), "");
  std::vector<GridAxis> huge(6, ParseGridArg("max_age=1:10000:1"));
  EXPECT_EQ(GridSize(huge), SIZE_MAX);  // saturates, no wrap to a small count
}

TEST(GridTest, ValuesAreCheckedAgainstTheTrackerSection) {
  EXPECT_EQ(CheckError("ldtrack", {"n_reid=0,5", "sigma_iou=0.7,0.9"}), "");
  EXPECT_EQ(CheckError("sort", {"max_agee=1,2"})
                .rfind("--grid max_agee=1,2: value 1: sort.max_agee: unknown key (known keys: ", 0),
            0u)
      << CheckError("sort", {"max_agee=1,2"});
  EXPECT_EQ(CheckError("ldtrack", {"sigma_cls=0.5,1.5"}),
            "--grid sigma_cls=0.5,1.5: value 1.5: ldtrack.sigma_cls: must be in (0, 1), got 1.5");
  EXPECT_NE(CheckError("ldtrack", {"n_reid=0.5"}).find("--grid n_reid=0.5: value 0.5:"),
            std::string::npos);
  EXPECT_EQ(CheckError("bytetrack", {"track_buffer=5", "track_buffer=10"}),
            "--grid track_buffer=10: parameter track_buffer is already on the grid");
  EXPECT_EQ(CheckError("fairmot", {"n_reid=1"}),
            "--tracker fairmot: not a tunable tracker (valid: ldtrack, sort, bytetrack, deepsort)");
}

TEST(GridTest, PointsAreTheProductLastAxisFastest) {
  const std::vector<GridAxis> axes = {ParseGridArg("max_age=1,3"), ParseGridArg("min_hits=1,2,3")};
  ASSERT_EQ(GridSize(axes), 6u);
  EXPECT_EQ(GridPointValues(axes, 0), (std::vector<std::string>{"1", "1"}));
  EXPECT_EQ(GridPointValues(axes, 2), (std::vector<std::string>{"1", "3"}));
  EXPECT_EQ(GridPointValues(axes, 4), (std::vector<std::string>{"3", "2"}));
  const RunConfig c = ApplyGridPoint(RunConfig{}, "sort", axes, GridPointValues(axes, 4));
  EXPECT_EQ(c.trackers.sort.max_age, 3);
  EXPECT_EQ(c.trackers.sort.min_hits, 2);
  EXPECT_EQ(GridPointYaml("sort", axes, {"3", "2"}), "sort:\n  max_age: 3\n  min_hits: 2\n");
  // the YAML is what `ldtrack run --config` reads
  EXPECT_EQ(
      ParseRunConfig(GridPointYaml("sort", axes, {"3", "2"}), "best.yaml").trackers.sort.min_hits,
      2);
}

}  // namespace
}  // namespace ldt::scenarios
