// ldtrack: the test bed's command-line program. Each subcommand registers itself from its own
// file (see commands.h); the work lives in the libraries.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "common/error.h"
#include "scenarios/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"ldtrack: simulation test bed for people tracking by a four-camera service robot"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ldtrack 0.1.0");
  // subcommands (one line each)
  ldt::cli::RegisterGenerateCommand(app);
  ldt::cli::RegisterPreviewCommand(app);
  ldt::cli::RegisterEvalCommand(app);
  ldt::cli::RegisterTrainCommand(app);
  ldt::cli::RegisterTrainReidCommand(app);
  ldt::cli::RegisterRunCommand(app);
  ldt::cli::RegisterRegressCommand(app);
  ldt::cli::RegisterTuneCommand(app);
  ldt::cli::RegisterMergeCommand(app);
  ldt::cli::RegisterAverageWeightsCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ldt::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
