// --shard K/N: parsing errors name the flag; the partition covers every item exactly once.
#include <gtest/gtest.h>

#include <set>

#include "common/error.h"
#include "scenarios/shard/shard.h"

namespace ldt::scenarios {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseShard(text, "--shard");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ShardTest, ParsesKOfN) {
  const ShardSpec s = ParseShard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.Text(), "2/5");
  EXPECT_TRUE(ParseShard("1/1").Whole());
}

TEST(ShardTest, BadValuesNameTheFlag) {
  EXPECT_EQ(ErrorOf("3"), "--shard 3: expected K/N (shard K of N, 1 <= K <= N), e.g. 2/8");
  EXPECT_EQ(ErrorOf("a/2"), "--shard a/2: K and N must be integers (K/N, 1 <= K <= N)");
  EXPECT_EQ(ErrorOf("0/4"), "--shard 0/4: K must be in [1, 4], got 0");
  EXPECT_EQ(ErrorOf("5/4"), "--shard 5/4: K must be in [1, 4], got 5");
  EXPECT_EQ(ErrorOf("1/0"), "--shard 1/0: N must be in [1, 100000], got 0");
  EXPECT_EQ(ErrorOf("1/2/3"), "--shard 1/2/3: expected K/N (shard K of N, 1 <= K <= N), e.g. 2/8");
}

TEST(ShardTest, PartitionCoversEveryItemExactlyOnce) {
  for (size_t items : {0, 1, 7, 23, 100}) {
    for (int n = 1; n <= 9; ++n) {
      std::vector<int> seen(items, 0);
      for (int k = 1; k <= n; ++k)
        for (size_t i : ShardItems(items, ShardSpec{k, n})) ++seen[i];
      for (size_t i = 0; i < items; ++i)
        EXPECT_EQ(seen[i], 1) << "item " << i << " of " << items << ", N = " << n;
    }
  }
  // item i goes to shard (i mod N) + 1
  EXPECT_EQ(ShardItems(7, ShardSpec{2, 3}), (std::vector<size_t>{1, 4}));
}

TEST(ShardTest, ByKeySortsFirstWhateverTheInputOrder) {
  const std::vector<std::string> a = {"c|s1", "a|s2", "b|s1", "a|s1"};
  const std::vector<std::string> b = {"a|s1", "b|s1", "a|s2", "c|s1"};
  for (int k = 1; k <= 2; ++k) {
    std::set<std::string> from_a, from_b;
    for (size_t i : ShardByKey(a, ShardSpec{k, 2})) from_a.insert(a[i]);
    for (size_t i : ShardByKey(b, ShardSpec{k, 2})) from_b.insert(b[i]);
    EXPECT_EQ(from_a, from_b);
  }
  // sorted: a|s1, a|s2, b|s1, c|s1 -> shard 1 gets a|s1 and b|s1
  std::vector<std::string> first;
  for (size_t i : ShardByKey(a, ShardSpec{1, 2})) first.push_back(a[i]);
  EXPECT_EQ(first, (std::vector<std::string>{"a|s1", "b|s1"}));
}

}  // namespace
}  // namespace ldt::scenarios
