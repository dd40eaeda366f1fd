// ldtrack: the test bed's command-line program. Each subcommand registers itself from its own
// file (see commands.h); the work lives in the libraries.
#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>

#include "common/error.h"
#include "scenarios/cli/commands.h"

namespace {

// "cannot <operation> 'path': <reason>" from libstdc++'s "filesystem error: cannot create
// directories: Not a directory [afile/sub]"
std::string FilesystemMessage(const std::filesystem::filesystem_error& e) {
  std::string what = e.what();
  const std::string prefix = "filesystem error: ";
  if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
  const size_t bracket = what.find(" [");
  if (bracket != std::string::npos) what = what.substr(0, bracket);
  std::string paths = "'" + e.path1().string() + "'";
  if (!e.path2().empty()) paths += " -> '" + e.path2().string() + "'";
  return paths + ": " + what;
}

}  // namespace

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
  ldt::cli::RegisterConvertWeightsCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ldt::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // a path the user gave that cannot be made or written (-o afile/sub, a read-only parent)
    std::cerr << "error: " << FilesystemMessage(e) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
