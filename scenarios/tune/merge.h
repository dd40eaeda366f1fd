#pragma once
// `ldtrack merge SHARD_OUT... -o OUT`: joins the outputs of `ldtrack tune --shard K/N` or
// `ldtrack regress --shard K/N` (each shard folder holds tune.json + tune.csv, or regress.json)
// into what the unsharded run writes: the same rows in the same order, the same best.yaml and
// plots, the same verdicts, table and JUnit cases. Shards must come from one run (same tracker,
// grid, metric, scenarios / tier) and cover every item exactly once.
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/regress/regress.h"
#include "scenarios/tune/tune_run.h"

namespace ldt::scenarios {

struct MergeSummary {
  std::string kind;       // "tune" or "regress"
  size_t items = 0;       // grid points or test cases
  RegressResult regress;  // kind "regress"
  TuneResult tune;        // kind "tune"
};

/// Merges tune shards (rows by point index; every point exactly once). Throws ldt::InputError
/// naming the shard folder that disagrees, a point given twice, or the missing points.
TuneResult MergeTune(const std::vector<TuneResult>& shards, const std::vector<std::string>& names);

/// Merges regress shards (cases by key; each case once). Throws ldt::InputError.
RegressResult MergeRegress(const std::vector<RegressResult>& shards,
                           const std::vector<std::string>& names);

/// Reads the shard folders, merges them and writes OUT (and `junit` for regress shards when
/// non-empty).
MergeSummary MergeOutputs(const std::vector<std::filesystem::path>& shards,
                          const std::filesystem::path& out, const std::filesystem::path& junit);

}  // namespace ldt::scenarios
