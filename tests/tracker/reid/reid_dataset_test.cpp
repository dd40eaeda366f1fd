#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "tracker/reid/reid_dataset.h"

using namespace ldt::tracker;
namespace fs = std::filesystem;

namespace {

fs::path MakeSequence(const std::string& name, const std::string& gt) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "img1");
  for (int f = 1; f <= 2; ++f) {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(10 * f, 100, 200));
    char file[32];
    std::snprintf(file, sizeof(file), "%06d.jpg", f);
    cv::imwrite((dir / "img1" / file).string(), image);
  }
  ldt::WriteFileAtomic(dir / "gt" / "gt.txt", gt);
  return dir;
}

}  // namespace

TEST(ReidDataset, KeepsPedestriansWithVisibilityAtLeastHalf) {
  const fs::path seq = MakeSequence("reid_ds_ok",
                                    "1,1,10,10,40,100,1,1,1.0\n"
                                    "1,2,100,20,40,100,1,1,0.5\n"
                                    "1,3,200,20,40,100,1,1,0.49\n"  // too hidden
                                    "1,4,150,20,40,100,1,7,1.0\n"   // static person class
                                    "2,1,14,10,40,100,1,1,0.9\n"
                                    "2,2,104,20,40,100,1,1,0.8\n");
  const auto samples = LoadMotReidSamples({seq}, ReidDatasetConfig{});
  fs::remove_all(seq);
  ASSERT_EQ(samples.size(), 4u);
  for (const ReidSample& s : samples) {
    EXPECT_EQ(s.crop.rows, 128);
    EXPECT_EQ(s.crop.cols, 64);
  }
  EXPECT_EQ(samples[0].identity, 0);
  EXPECT_EQ(samples[1].identity, 1);
  EXPECT_EQ(samples[2].identity, 0);
  EXPECT_EQ(samples[3].identity, 1);
}

TEST(ReidDataset, MalformedRowNamesFileLineAndField) {
  const fs::path seq =
      MakeSequence("reid_ds_bad", "1,1,10,10,40,100,1,1,1.0\n1,2,abc,20,40,100,1,1,1\n");
  try {
    LoadMotReidSamples({seq}, ReidDatasetConfig{});
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (seq / "gt" / "gt.txt").string() + ":2: malformed row: left 'abc' is not a number");
  }
  fs::remove_all(seq);
}

TEST(ReidDataset, MissingGroundTruthIsNamed) {
  const fs::path dir = fs::temp_directory_path() / ("reid_ds_empty_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  try {
    LoadMotReidSamples({dir}, ReidDatasetConfig{});
    FAIL() << "expected InputError";
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "gt" / "gt.txt").string() + ": file missing");
  }
  fs::remove_all(dir);
}
