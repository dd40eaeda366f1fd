// `ldtrack generate` end to end at low resolution: layout, determinism, resume, refusal.
#include "scenarios/generate/generate_dataset.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/atomic_file.h"
#include "common/error.h"
#include "scenarios/scenario/scenario_loader.h"

namespace ldt::scenarios {
namespace {
namespace fs = std::filesystem;

ScenarioSpec Small() {
  return ParseScenario(R"(name: small
scene: corridor
frames: 6
seed: 11
cameras: [front, back]
robot:
  motion: {type: translation, start: [-2, 0, 0], velocity: [0.3, 0]}
people:
  - {count: 3, spawn_region: spawn_east, goal_region: goal_west, spawn_interval: 0.1}
  - {count: 1, spawn: [1.5, 0.5], behaviour: stand}
  - {count: 1, spawn: [-4.5, 0.5], behaviour: stand}
render: {width: 160, height: 120}
)",
                       "small.yaml");
}

fs::path Fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ldt_generate_" + name);
  fs::remove_all(p);
  return p;
}

TEST(Generate, WritesTheMotChallengeLayout) {
  const fs::path out = Fresh("layout");
  GenerateOptions o;
  o.out = out;
  o.progress = false;
  const auto summary = GenerateDataset(Small(), o);
  EXPECT_EQ(summary.frames_rendered, 6);
  for (const char* cam : {"front", "back"}) {
    const fs::path seq = out / (std::string("small-") + cam);
    EXPECT_TRUE(fs::exists(seq / "img1" / "000006.jpg"));
    EXPECT_FALSE(fs::exists(seq / "img1" / "000007.jpg"));
    EXPECT_TRUE(fs::exists(seq / "gt" / "extra.csv"));
    EXPECT_TRUE(fs::exists(seq / "gt" / "camera.csv"));
    EXPECT_TRUE(fs::exists(seq / "annotations.coco.json"));
    EXPECT_FALSE(fs::exists(seq / ".progress.jsonl"));
    EXPECT_EQ(
        ReadFile(seq / "seqinfo.ini"),
        std::string("[Sequence]\nname=small-") + cam +
            "\nimDir=img1\nframeRate=30\nseqLength=6\nimWidth=160\nimHeight=120\nimExt=.jpg\n");
  }
  // people stand in front of and behind the robot: both cameras have rows
  const std::string front = ReadFile(out / "small-front" / "gt" / "gt.txt");
  const std::string back = ReadFile(out / "small-back" / "gt" / "gt.txt");
  EXPECT_NE(front.find("1,"), std::string::npos);
  EXPECT_FALSE(back.empty());
  // every row: frame,id,left,top,width,height,conf,class,visibility with frames from 1
  EXPECT_EQ(front.rfind("1,", 0), 0u);
}

TEST(Generate, SameSeedGivesByteIdenticalOutput) {
  GenerateOptions o;
  o.progress = false;
  o.out = Fresh("det_a");
  GenerateDataset(Small(), o);
  o.out = Fresh("det_b");
  GenerateDataset(Small(), o);
  const fs::path a = fs::temp_directory_path() / "ldt_generate_det_a";
  for (const char* f : {"gt/gt.txt", "gt/extra.csv", "img1/000004.jpg"}) {
    EXPECT_EQ(ReadFile(a / "small-front" / f), ReadFile(o.out / "small-front" / f)) << f;
  }
}

TEST(Generate, RefusesNonEmptyOutputAndResumesToTheSameFiles) {
  GenerateOptions o;
  o.progress = false;
  o.out = Fresh("full");
  GenerateDataset(Small(), o);
  const std::string full_gt = ReadFile(o.out / "small-front" / "gt" / "gt.txt");
  // non-empty OUT without --resume/--force
  try {
    GenerateDataset(Small(), o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("folder is not empty; use --resume"), std::string::npos);
  }
  // an interrupted run: three frames, then stop; nothing looks finished
  GenerateOptions partial = o;
  partial.out = Fresh("partial");
  partial.stop_after_frames = 3;
  EXPECT_EQ(GenerateDataset(Small(), partial).frames_rendered, 3);
  EXPECT_FALSE(fs::exists(partial.out / "small-front" / "seqinfo.ini"));
  EXPECT_FALSE(fs::exists(partial.out / "small-front" / "gt" / "gt.txt"));
  // resume: frames 4-6 are rendered, files identical to the uninterrupted run
  partial.stop_after_frames = 0;
  partial.existing = ExistingOutput::kResume;
  const auto summary = GenerateDataset(Small(), partial);
  EXPECT_EQ(summary.frames_resumed, 3);
  EXPECT_EQ(summary.frames_rendered, 3);
  EXPECT_EQ(ReadFile(partial.out / "small-front" / "gt" / "gt.txt"), full_gt);
  EXPECT_EQ(ReadFile(partial.out / "small-back" / "gt" / "extra.csv"),
            ReadFile(o.out / "small-back" / "gt" / "extra.csv"));
  // a resume of a different run is refused
  ScenarioSpec other = Small();
  other.seed = 12;
  try {
    GenerateDataset(other, partial);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the folder holds a different run"), std::string::npos);
  }
  // issue 13, case 4: the same name, seed and frames from an edited scenario file (a standing
  // person moved) joined the old and the new run in one dataset
  const ScenarioSpec edited = ParseScenario(
      Small().source_text.replace(Small().source_text.find("[1.5, 0.5]"), 10, "[2.5, 0.5]"),
      "small.yaml");
  try {
    GenerateDataset(edited, partial);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("differs in content (the scenario or robot file was edited)"),
        std::string::npos)
        << e.what();
  }
  // --force starts over
  partial.existing = ExistingOutput::kForce;
  EXPECT_EQ(GenerateDataset(other, partial).frames_rendered, 6);
}

}  // namespace
}  // namespace ldt::scenarios
