#pragma once
// Each ldtrack subcommand lives in its own <name>_command.cpp and registers itself on the app.
// A registered callback throws ldt::InputError for bad input; main() turns that into exit code 2.
#include <CLI/CLI.hpp>

namespace ldt::cli {

/// The check of every --seed: a whole number >= 0 ("-1" would wrap to 2^64 - 1 in the unsigned
/// seed); the message names the value.
inline CLI::Validator SeedValue() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return "a seed is a whole number >= 0, got " + text;
        return "";
      },
      "SEED>=0");
}

/// Adds `ldtrack eval` (score MOTChallenge results against ground truth).
void RegisterEvalCommand(CLI::App& app);

/// Adds `ldtrack train` (train LDTrack on generated MOTChallenge sequences).
void RegisterTrainCommand(CLI::App& app);

/// Adds `ldtrack generate` (render a scenario to MOTChallenge sequences).
void RegisterGenerateCommand(CLI::App& app);

/// Adds `ldtrack preview` (a contact sheet of a scenario: cameras x times, ground-truth boxes).
void RegisterPreviewCommand(CLI::App& app);

/// Adds `ldtrack train-reid` (train DeepSORT's re-identification CNN on generated sequences).
void RegisterTrainReidCommand(CLI::App& app);

/// Adds `ldtrack run` (track and score a scenario or a generated dataset).
void RegisterRunCommand(CLI::App& app);

/// Adds `ldtrack regress` (suite scenarios against their expectations; JUnit XML).
void RegisterRegressCommand(CLI::App& app);

/// Adds `ldtrack tune` (parameter grids with cached frames and detections).
void RegisterTuneCommand(CLI::App& app);

/// Adds `ldtrack merge` (join --shard K/N outputs of tune or regress).
void RegisterMergeCommand(CLI::App& app);

/// `ldtrack average-weights WEIGHTS... -o OUT`: checkpoint averaging of LDTrack weights.
void RegisterAverageWeightsCommand(CLI::App& app);

/// `ldtrack convert-weights WEIGHTS -o OUT [--precision float16|float32]`: LDTrack weights in
/// another precision.
void RegisterConvertWeightsCommand(CLI::App& app);

}  // namespace ldt::cli
