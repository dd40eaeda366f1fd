#pragma once
// Command-line arguments shared by the subcommands that take a scenario:
// [SCENARIO.yaml] [--frames N] [--cameras front,left,back,right] [--seed S].
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario/scenario_spec.h"

namespace ldt::cli {

struct ScenarioArgs {
  std::string scenario;  // empty: the embedded default
  std::optional<int> frames;
  std::optional<uint64_t> seed;
  std::vector<std::string> cameras;  // empty: the scenario's
};

/// Registers the positional SCENARIO and --frames/--cameras/--seed on `cmd`.
void AddScenarioArgs(CLI::App* cmd, ScenarioArgs* args);

/// Loads (or takes the default) scenario and applies the overrides; throws ldt::InputError.
scenarios::ScenarioSpec LoadScenarioFromArgs(const ScenarioArgs& args);

}  // namespace ldt::cli
