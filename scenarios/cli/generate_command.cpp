// `ldtrack generate`: render a scenario headless to MOTChallenge sequences, one per camera.
#include <iostream>
#include <optional>

#include "common/error.h"
#include "common/text.h"
#include "scenarios/cli/commands.h"
#include "scenarios/cli/scenario_args.h"
#include "scenarios/generate/generate_dataset.h"
#include "scenarios/scenario/scenario_loader.h"
#include "scenarios/shard/shard.h"

namespace ldt::cli {
namespace {

// the seeds one generate call renders: the scenario's own seed, or its train / test / all list
std::vector<uint64_t> SeedItems(const scenarios::ScenarioSpec& base, const std::string& seed_set) {
  if (seed_set.empty()) return {base.seed};
  if (seed_set != "train" && seed_set != "test" && seed_set != "all")
    throw InputError("--seed-set " + seed_set + ": expected train, test or all");
  std::vector<uint64_t> seeds;
  if (seed_set != "test") seeds = base.train_seeds;
  if (seed_set != "train")
    seeds.insert(seeds.end(), base.test_seeds.begin(), base.test_seeds.end());
  if (seeds.empty())
    throw InputError("--seed-set " + seed_set + ": scenario " + base.name + " lists no such seeds");
  return seeds;
}

void PrintSummary(const scenarios::ScenarioSpec& spec, const std::filesystem::path& out,
                  const scenarios::GenerateSummary& summary) {
  std::cout << "scenario " << spec.name << " (seed " << spec.seed << "): " << spec.frames
            << " frames x " << summary.cameras << " cameras";
  if (summary.frames_resumed > 0) std::cout << ", " << summary.frames_resumed << " resumed";
  if (summary.frames_rendered > 0)
    std::cout << ", " << FormatFixed(summary.CameraFramesPerSecond(), 1) << " camera-frames/s";
  std::cout << "\n";
  for (const auto& s : summary.sequences) std::cout << "  " << (out / s).string() << "\n";
}

}  // namespace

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
  auto* f =
      cmd->add_flag("--force", *force, "Remove this scenario's sequences in OUT and start over");
  r->excludes(f);
  cmd->add_flag("-q,--quiet", *quiet, "No progress bar");
  auto seed_set = std::make_shared<std::string>();
  auto shard = std::make_shared<std::string>("1/1");
  cmd->add_option("--seed-set", *seed_set,
                  "Generate every seed of the scenario's train, test or all seed lists, "
                  "each into OUT/seed-<seed>/ (the items --shard partitions)");
  cmd->add_option("--shard", *shard, "Generate shard K of N (K/N) of the scenario x seed items");
  cmd->callback([=]() {
    const scenarios::ShardSpec shard_spec = scenarios::ParseShard(*shard, "--shard");
    const scenarios::ScenarioSpec base = LoadScenarioFromArgs(*args);
    if (!seed_set->empty() && args->seed)
      throw InputError("--seed and --seed-set exclude each other (--seed-set " + *seed_set +
                       " takes the scenario's own seed list)");
    const std::vector<uint64_t> seeds = SeedItems(base, *seed_set);
    std::vector<std::string> keys;
    for (uint64_t s : seeds) keys.push_back(base.name + "|s" + std::to_string(s));
    const std::vector<size_t> mine = scenarios::ShardByKey(keys, shard_spec);
    if (mine.empty()) std::cout << "shard " << shard_spec.Text() << ": no items\n";
    for (size_t item : mine) {
      scenarios::ScenarioSpec spec = base;
      std::filesystem::path item_out = *out;
      if (!seed_set->empty()) {
        scenarios::ApplyOverrides(&spec, std::nullopt, seeds[item], {});
        item_out /= "seed-" + std::to_string(seeds[item]);
      }
      scenarios::GenerateOptions options;
      options.out = item_out;
      options.existing = *resume  ? scenarios::ExistingOutput::kResume
                         : *force ? scenarios::ExistingOutput::kForce
                                  : scenarios::ExistingOutput::kRefuse;
      options.progress = !*quiet;
      PrintSummary(spec, item_out, scenarios::GenerateDataset(spec, options));
    }
  });
}

}  // namespace ldt::cli
