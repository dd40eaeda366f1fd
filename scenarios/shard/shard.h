#pragma once
// `--shard K/N`: a deterministic partition of work items over N jobs. Items are sorted by a
// stable key (scenario name, seed, grid point index, ...); item i of that order goes to shard
// (i mod N) + 1. Every item lands in exactly one shard, whatever the machine or the job order.
#include <cstddef>
#include <string>
#include <vector>

namespace ldt::scenarios {

/// Shard K of N (1 <= K <= N). The default 1/1 is the whole run.
struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  bool Whole() const { return count == 1; }
  /// True when item `i` (0-based position in the sorted item list) belongs to this shard.
  bool Owns(size_t i) const {
    return static_cast<int>(i % static_cast<size_t>(count)) == index - 1;
  }
  /// "K/N".
  std::string Text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "K/N" given to `flag` (e.g. "--shard"). Throws ldt::InputError naming the flag and the
/// value: not of the form K/N, N < 1, K outside 1..N.
ShardSpec ParseShard(const std::string& text, const std::string& flag = "--shard");

/// Positions (0-based, ascending) of the `item_count` items owned by `shard`.
std::vector<size_t> ShardItems(size_t item_count, const ShardSpec& shard);

/// Sorts `keys` (stable keys of the items) and returns the positions, in that sorted order, of the
/// items owned by `shard`, as indices into `keys`. Equal keys are a bug (LDT_CHECK).
std::vector<size_t> ShardByKey(const std::vector<std::string>& keys, const ShardSpec& shard);

}  // namespace ldt::scenarios
