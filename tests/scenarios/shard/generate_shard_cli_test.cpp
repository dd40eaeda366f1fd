// `ldtrack generate --seed-set ... --shard K/N` through the binary: the shards together render
// every seed of the set exactly once, each into OUT/seed-<seed>/; bad combinations are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "tests/common/run_ldtrack.h"

namespace fs = std::filesystem;

namespace {

using ldt::testing::RunLdtrack;

const std::string kScenario =
    std::string(LDTRACK_SOURCE_DIR) + "/scenarios/suite/focus_crossing_occlusion.yaml";

fs::path TempRoot(const std::string& name) {
  const fs::path root =
      fs::temp_directory_path() / ("ldtrack_gen_shard_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(root);
  fs::create_directories(root);
  return root;
}

TEST(GenerateShardCli, ShardsCoverTheSeedSetExactlyOnce) {
  const fs::path root = TempRoot("cover");
  std::multiset<std::string> seen;
  for (int k = 1; k <= 2; ++k) {
    const fs::path out = root / ("shard" + std::to_string(k));
    const auto r = RunLdtrack("generate " + kScenario + " --seed-set all --shard " +
                              std::to_string(k) + "/2 --frames 2 -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const auto& e : fs::directory_iterator(out)) {
      seen.insert(e.path().filename().string());
      EXPECT_TRUE(fs::exists(e.path() / "focus_crossing_occlusion-front" / "gt" / "gt.txt"))
          << e.path();
    }
  }
  // the scenario's train seeds 701-703 and test seeds 751-752
  const std::multiset<std::string> expected = {"seed-701", "seed-702", "seed-703", "seed-751",
                                               "seed-752"};
  EXPECT_EQ(seen, expected);
  fs::remove_all(root);
}

TEST(GenerateShardCli, RefusesBadSeedSets) {
  const fs::path root = TempRoot("bad");
  auto r = RunLdtrack("generate " + kScenario + " --seed-set some -o " + (root / "a").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--seed-set some: expected train, test or all"), std::string::npos)
      << r.output;
  r = RunLdtrack("generate " + kScenario + " --seed-set test --seed 3 -o " + (root / "b").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--seed and --seed-set exclude each other"), std::string::npos)
      << r.output;
  r = RunLdtrack("generate --seed-set test -o " +
                 (root / "c").string());  // the default lists no seeds
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("lists no such seeds"), std::string::npos) << r.output;
  r = RunLdtrack("generate " + kScenario + " --seed-set all --shard 3/2 -o " +
                 (root / "d").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  fs::remove_all(root);
}

}  // namespace
