#include "scenarios/cli/scenario_args.h"

#include "scenarios/cli/commands.h"
#include "scenarios/scenario/scenario_loader.h"

namespace ldt::cli {

void AddScenarioArgs(CLI::App* cmd, ScenarioArgs* args) {
  cmd->add_option("scenario", args->scenario,
                  "Scenario YAML file (default: the embedded default scenario)");
  cmd->add_option("--frames", args->frames, "Number of frames (overrides the scenario)");
  cmd->add_option("--seed", args->seed, "Random seed (overrides the scenario)")->check(SeedValue());
  cmd->add_option("--cameras", args->cameras,
                  "Cameras to render, comma-separated (default: the scenario's)")
      ->delimiter(',');
}

scenarios::ScenarioSpec LoadScenarioFromArgs(const ScenarioArgs& args) {
  scenarios::ScenarioSpec spec = args.scenario.empty() ? scenarios::LoadDefaultScenario()
                                                       : scenarios::LoadScenarioFile(args.scenario);
  scenarios::ApplyOverrides(&spec, args.frames, args.seed, args.cameras);
  return spec;
}

}  // namespace ldt::cli
