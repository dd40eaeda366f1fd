// ldtrack: the test bed's command-line program. Subcommands register themselves below; the work
// lives in the libraries.
#include <CLI/CLI.hpp>
#include <iostream>

#include "common/error.h"

int main(int argc, char** argv) {
  CLI::App app{"ldtrack: simulation test bed for people tracking by a four-camera service robot"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ldt::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
