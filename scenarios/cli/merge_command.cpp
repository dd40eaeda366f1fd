// `ldtrack merge`: join the shard outputs of `ldtrack tune --shard` or `ldtrack regress --shard`.
#include <iostream>
#include <memory>

#include "common/error.h"
#include "scenarios/cli/commands.h"
#include "scenarios/regress/regress.h"
#include "scenarios/tune/merge.h"

namespace ldt::cli {

void RegisterMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge",
      "Combine shard outputs (SHARD_OUT folders of `ldtrack tune --shard K/N` or `ldtrack regress\n"
      "--shard K/N`) into OUT, exactly as the unsharded run writes it. For regress shards the "
      "exit\n"
      "code is 1 when any case fails.");
  auto shards = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto junit = std::make_shared<std::string>();
  cmd->add_option("SHARD_OUT", *shards, "Shard output folders")->required();
  cmd->add_option("-o,--out", *out, "Merged output folder")->required();
  cmd->add_option("--junit", *junit, "Regress shards: also write JUnit XML here");
  cmd->callback([=]() {
    std::vector<std::filesystem::path> dirs(shards->begin(), shards->end());
    const scenarios::MergeSummary m = scenarios::MergeOutputs(dirs, *out, *junit);
    std::cout << "merged " << dirs.size() << " " << m.kind << " shards: " << m.items
              << (m.kind == "tune" ? " grid points" : " cases") << " -> " << *out << "\n";
    if (m.kind == "regress") {
      for (const std::string& line : scenarios::FailureLines(m.regress)) std::cout << line << "\n";
      if (m.regress.Failures() > 0) throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace ldt::cli
