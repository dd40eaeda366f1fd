// `ldtrack convert-weights`: rewrites an LDTrack weights file in float32 or float16.
#include <iostream>
#include <memory>
#include <string>

#include "scenarios/cli/commands.h"
#include "tracker/ldtrack/weights.h"

namespace ldt::cli {

void RegisterConvertWeightsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "convert-weights",
      "Rewrite an LDTrack weights file (and its JSON) in another precision. float16 halves the\n"
      "file (the small profile: 20.9 -> 10.5 MB); every command loads either precision as\n"
      "float32, so a float16 file runs as its rounded float32 values.");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto precision = std::make_shared<std::string>("float16");
  cmd->add_option("WEIGHTS", *input, "Weights file to read (.pt, with its .json)")->required();
  cmd->add_option("-o,--output", *output, "Weights file to write (OUT.pt; OUT.json beside)")
      ->required();
  cmd->add_option("--precision", *precision, "float16 or float32")
      ->check(CLI::IsMember({"float16", "float32"}))
      ->capture_default_str();
  cmd->callback([=]() {
    tracker::ldtrack::ConvertWeights(*input, *output,
                                     tracker::ldtrack::WeightsPrecisionFromText(*precision));
    std::cout << "wrote " << *output << " (" << *precision << ")\n";
  });
}

}  // namespace ldt::cli
