// SPDX-License-Identifier: GPL-3.0-or-later
// telltale-cli: the command-line front end.
#include <CLI/CLI.hpp>
#include <iostream>
#include "telltale/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Telltale: upwind sail aerodynamics and flying-shape prediction"};
  app.set_version_flag("--version", std::string("telltale-cli ") + telltale::kVersion);
  app.require_subcommand(0, 1);
  CLI11_PARSE(app, argc, argv);
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
  }
  return 0;
}
