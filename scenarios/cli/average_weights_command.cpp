// `ldtrack average-weights`: checkpoint averaging of LDTrack weights files (same model config).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/cli/commands.h"
#include "tracker/ldtrack/weights.h"

namespace ldt::cli {

void RegisterAverageWeightsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "average-weights",
      "Average LDTrack weights files element-wise (checkpoint averaging, as SWA does with the\n"
      "snapshots of a run at a constant low learning rate). All inputs need the same model "
      "config,\n"
      "except the box-query counts (num_boxes, inference_boxes), which shape no tensor; OUT.pt\n"
      "gets the mean and OUT.json the first input's config (thresholds included).");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto output = std::make_shared<std::string>();
  cmd->add_option("WEIGHTS", *inputs, "Two or more weights files (.pt, each with its .json)")
      ->required()
      ->expected(2, -1);
  cmd->add_option("-o,--output", *output, "Weights file to write (OUT.pt; OUT.json beside)")
      ->required();
  auto precision = std::make_shared<std::string>("float32");
  cmd->add_option("--precision", *precision,
                  "How OUT.pt stores its tensors: float32, or float16 (half the file)")
      ->check(CLI::IsMember({"float16", "float32"}))
      ->capture_default_str();
  cmd->callback([=]() {
    std::vector<std::filesystem::path> paths(inputs->begin(), inputs->end());
    tracker::ldtrack::AverageWeights(paths, *output,
                                     tracker::ldtrack::WeightsPrecisionFromText(*precision));
    std::cout << "averaged " << paths.size() << " weights files into " << *output << "\n";
  });
}

}  // namespace ldt::cli
