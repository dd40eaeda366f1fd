#include "scenarios/tune/merge.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "scenarios/shard/shard.h"
#include "scenarios/tune/tune_outputs.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;

TuneResult MergeTune(const std::vector<TuneResult>& shards, const std::vector<std::string>& names) {
  LDT_CHECK(!shards.empty() && shards.size() == names.size(), "merge needs shards with names");
  TuneResult m = shards.front();
  m.rows.clear();
  m.shard = "1/1";
  for (size_t i = 0; i < shards.size(); ++i) {
    const TuneResult& s = shards[i];
    bool same = s.tracker == m.tracker && s.detector == m.detector && s.metric == m.metric &&
                s.scenarios == m.scenarios && s.grid_size == m.grid_size &&
                s.axes.size() == m.axes.size();
    for (size_t k = 0; same && k < s.axes.size(); ++k)
      same = s.axes[k].name == m.axes[k].name && s.axes[k].values == m.axes[k].values;
    if (!same)
      throw InputError(names[i] + ": not a shard of the same tune run as " + names[0] +
                       " (tracker, grid, metric or scenarios differ)");
    m.rows.insert(m.rows.end(), s.rows.begin(), s.rows.end());
  }
  std::stable_sort(m.rows.begin(), m.rows.end(),
                   [](const TuneRow& a, const TuneRow& b) { return a.point < b.point; });
  for (size_t i = 1; i < m.rows.size(); ++i)
    if (m.rows[i].point == m.rows[i - 1].point)
      throw InputError("grid point " + std::to_string(m.rows[i].point) + " appears in two shards");
  if (m.rows.size() != m.grid_size) {
    std::string missing;
    size_t next = 0, shown = 0;
    for (size_t p = 0; p < m.grid_size && shown < 10; ++p) {
      if (next < m.rows.size() && m.rows[next].point == p) {
        ++next;
        continue;
      }
      missing += (missing.empty() ? "" : ", ") + std::to_string(p);
      ++shown;
    }
    throw InputError("shards hold " + std::to_string(m.rows.size()) + " of " +
                     std::to_string(m.grid_size) + " grid points; missing points: " + missing +
                     (shown == 10 ? ", ..." : ""));
  }
  return m;
}

RegressResult MergeRegress(const std::vector<RegressResult>& shards,
                           const std::vector<std::string>& names) {
  LDT_CHECK(!shards.empty() && shards.size() == names.size(), "merge needs shards with names");
  RegressResult m;
  m.tier = shards.front().tier;
  m.shard = "1/1";
  m.all_items = shards.front().all_items;
  // every shard K/N of one run, each once
  const int count = ParseShard(shards.front().shard, names.front() + ": shard").count;
  std::vector<std::string> given(count);
  for (size_t i = 0; i < shards.size(); ++i) {
    if (shards[i].tier != m.tier)
      throw InputError(names[i] + ": tier " + shards[i].tier + " differs from " + names[0] + "'s " +
                       m.tier);
    const ShardSpec spec = ParseShard(shards[i].shard, names[i] + ": shard");
    if (spec.count != count)
      throw InputError(names[i] + ": shard " + shards[i].shard + " is not of the same split as " +
                       names[0] + "'s " + shards.front().shard);
    if (!given[spec.index - 1].empty())
      throw InputError(names[i] + ": shard " + shards[i].shard + " is given twice (also " +
                       given[spec.index - 1] + ")");
    given[spec.index - 1] = names[i];
    if (shards[i].all_items != m.all_items)
      throw InputError(names[i] + ": not a shard of the same regress run as " + names[0] +
                       " (its work items differ)");
    m.cases.insert(m.cases.end(), shards[i].cases.begin(), shards[i].cases.end());
  }
  std::vector<std::string> missing;
  for (int k = 1; k <= count; ++k) {
    if (!given[k - 1].empty()) continue;
    std::string items;
    for (size_t index : ShardByKey(m.all_items, ShardSpec{k, count}))
      items += (items.empty() ? "" : ", ") + m.all_items[index];
    missing.push_back(std::to_string(k) + "/" + std::to_string(count) +
                      (m.all_items.empty()
                           ? ""
                           : " (" + (items.empty() ? std::string("no items") : items) + ")"));
  }
  if (!missing.empty()) throw InputError("missing regress shards: " + Join(missing, "; "));
  std::stable_sort(m.cases.begin(), m.cases.end(),
                   [](const RegressCase& a, const RegressCase& b) { return a.Key() < b.Key(); });
  for (size_t i = 1; i < m.cases.size(); ++i)
    if (m.cases[i].Key() == m.cases[i - 1].Key())
      throw InputError("test case " + m.cases[i].Key() + " appears in two shards");
  return m;
}

MergeSummary MergeOutputs(const std::vector<fs::path>& shards, const fs::path& out,
                          const fs::path& junit) {
  if (shards.empty()) throw InputError("give the shard output folders to merge");
  if (out.empty()) throw InputError("give -o OUT");
  std::vector<std::string> names;
  for (const fs::path& s : shards) {
    if (!fs::is_directory(s)) throw InputError(s.string() + ": not a folder");
    if (fs::weakly_canonical(s) == fs::weakly_canonical(out))
      throw InputError("-o " + out.string() + ": is one of the shard folders");
    names.push_back(s.string());
  }
  MergeSummary summary;
  const bool tune = fs::exists(shards.front() / "tune.json");
  const bool regress = fs::exists(shards.front() / "regress.json");
  if (!tune && !regress)
    throw InputError(names.front() + ": holds neither tune.json nor regress.json");
  fs::create_directories(out);
  if (tune) {
    std::vector<TuneResult> parts;
    for (const fs::path& s : shards) parts.push_back(ReadTuneOutputs(s));
    summary.kind = "tune";
    summary.tune = MergeTune(parts, names);
    summary.items = summary.tune.rows.size();
    WriteTuneOutputs(summary.tune, out);
  } else {
    std::vector<RegressResult> parts;
    for (size_t i = 0; i < shards.size(); ++i) {
      const fs::path f = shards[i] / "regress.json";
      if (!fs::exists(f))
        throw InputError(f.string() + ": not found (the shards are not all regress outputs)");
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(ReadFile(f));
      } catch (const nlohmann::json::exception& e) {
        throw InputError(f.string() + ": not valid JSON: " + e.what());
      }
      parts.push_back(RegressFromJson(j, f.string()));
    }
    summary.kind = "regress";
    summary.regress = MergeRegress(parts, names);
    summary.items = summary.regress.cases.size();
    WriteRegressOutputs(summary.regress, out, junit);
  }
  return summary;
}

}  // namespace ldt::scenarios
