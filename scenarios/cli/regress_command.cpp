// `ldtrack regress`: run the suite scenarios that carry expectations, headless, and check them.
#include <iostream>
#include <memory>

#include "common/error.h"
#include "scenarios/cli/commands.h"
#include "scenarios/regress/regress.h"

namespace ldt::cli {

void RegisterRegressCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "regress",
      "Run every suite scenario that has expectations (for the chosen tier) headless with the sim\n"
      "detector (or the expectation's detector), score it and compare with the thresholds. Prints "
      "a\n"
      "table and one FAIL line per failing metric; exit code 1 when any case fails. OUT gets\n"
      "regress.json, regress.md and runs/<scenario>-s<seed>-<detector>/ (the `ldtrack run` "
      "output).");
  auto o = std::make_shared<scenarios::RegressOptions>();
  auto suite = std::make_shared<std::string>("scenarios/suite");
  auto junit = std::make_shared<std::string>();
  auto shard = std::make_shared<std::string>("1/1");
  auto out = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("--suite", *suite,
                  "Folder of scenario *.yaml files, or one file (default scenarios/suite)");
  cmd->add_option("--trackers", o->trackers, "Only these trackers' expectations (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--tier", o->tier,
                  "short (the scenarios' tiers.short: CI-sized) or full (default)");
  cmd->add_option("--junit", *junit, "Also write JUnit XML here");
  cmd->add_option("--shard", *shard,
                  "Run shard K of N (K/N) of the scenario x seed x detector items");
  cmd->add_option("-o,--out", *out, "Output folder")->required();
  cmd->add_flag("-q,--quiet", *quiet, "No progress lines");
  cmd->callback([=]() {
    o->suite = *suite;
    o->shard = scenarios::ParseShard(*shard, "--shard");
    o->out = *out;
    o->progress = !*quiet;
    const scenarios::RegressResult r = scenarios::RunRegression(*o);
    scenarios::WriteRegressOutputs(r, o->out, *junit);
    std::cout << scenarios::RegressTable(r) << "\n";
    const auto failures = scenarios::FailureLines(r);
    for (const std::string& line : failures) std::cout << line << "\n";
    std::cout << (r.cases.size() - r.Failures()) << " of " << r.cases.size() << " cases pass (tier "
              << r.tier << ", shard " << r.shard << ")\n";
    if (r.Failures() > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace ldt::cli
