// `ldtrack generate`: render a scenario headless to MOTChallenge sequences, one per camera.
#include <iostream>
#include <optional>

#include "common/error.h"
#include "common/text.h"
#include "scenarios/cli/commands.h"
#include "scenarios/cli/scenario_args.h"
#include "scenarios/generate/generate_dataset.h"

namespace ldt::cli {

void RegisterGenerateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "generate",
      "Render a scenario headless and write one MOTChallenge sequence per robot camera to\n"
      "OUT/<scenario>-<camera>/ (img1/*.jpg, gt/gt.txt, gt/extra.csv, gt/camera.csv,\n"
      "annotations.coco.json, seqinfo.ini). Without SCENARIO the embedded default is used.");
  auto args = std::make_shared<ScenarioArgs>();
  auto out = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  auto force = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  AddScenarioArgs(cmd, args.get());
  cmd->add_option("-o,--out", *out, "Output folder (refused when not empty, see --resume/--force)")
      ->required();
  auto* r = cmd->add_flag("--resume", *resume, "Continue an interrupted run in OUT");
  auto* f = cmd->add_flag("--force", *force, "Remove this scenario's sequences in OUT and start over");
  r->excludes(f);
  cmd->add_flag("-q,--quiet", *quiet, "No progress bar");
  cmd->callback([=]() {
    const scenarios::ScenarioSpec spec = LoadScenarioFromArgs(*args);
    scenarios::GenerateOptions options;
    options.out = *out;
    options.existing = *resume  ? scenarios::ExistingOutput::kResume
                       : *force ? scenarios::ExistingOutput::kForce
                                : scenarios::ExistingOutput::kRefuse;
    options.progress = !*quiet;
    const auto summary = scenarios::GenerateDataset(spec, options);
    std::cout << "scenario " << spec.name << " (seed " << spec.seed << "): " << spec.frames
              << " frames x " << summary.cameras << " cameras";
    if (summary.frames_resumed > 0) std::cout << ", " << summary.frames_resumed << " resumed";
    if (summary.frames_rendered > 0)
      std::cout << ", " << FormatFixed(summary.CameraFramesPerSecond(), 1) << " camera-frames/s";
    std::cout << "\n";
    for (const auto& s : summary.sequences) std::cout << "  " << (std::filesystem::path(*out) / s).string() << "\n";
  });
}

}  // namespace ldt::cli
