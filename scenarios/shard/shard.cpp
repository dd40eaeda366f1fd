#include "scenarios/shard/shard.h"

#include <algorithm>
#include <numeric>

#include "common/error.h"
#include "common/text.h"

namespace ldt::scenarios {

ShardSpec ParseShard(const std::string& text, const std::string& flag) {
  const std::vector<std::string> parts = Split(text, '/');
  const auto fail = [&](const std::string& why) -> ShardSpec {
    throw InputError(flag + " " + text + ": " + why);
  };
  if (parts.size() != 2) return fail("expected K/N (shard K of N, 1 <= K <= N), e.g. 2/8");
  const std::optional<long long> k = ParseInt(Trim(parts[0])), n = ParseInt(Trim(parts[1]));
  if (!k || !n) return fail("K and N must be integers (K/N, 1 <= K <= N)");
  if (*n < 1 || *n > 100000) return fail("N must be in [1, 100000], got " + std::to_string(*n));
  if (*k < 1 || *k > *n)
    return fail("K must be in [1, " + std::to_string(*n) + "], got " + std::to_string(*k));
  return ShardSpec{static_cast<int>(*k), static_cast<int>(*n)};
}

std::vector<size_t> ShardItems(size_t item_count, const ShardSpec& shard) {
  std::vector<size_t> items;
  for (size_t i = 0; i < item_count; ++i)
    if (shard.Owns(i)) items.push_back(i);
  return items;
}

std::vector<size_t> ShardByKey(const std::vector<std::string>& keys, const ShardSpec& shard) {
  std::vector<size_t> order(keys.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return keys[a] < keys[b]; });
  for (size_t i = 1; i < order.size(); ++i)
    LDT_CHECK(keys[order[i - 1]] != keys[order[i]],
              "two shard items share the key " << keys[order[i]]);
  std::vector<size_t> owned;
  for (size_t i = 0; i < order.size(); ++i)
    if (shard.Owns(i)) owned.push_back(order[i]);
  return owned;
}

}  // namespace ldt::scenarios
