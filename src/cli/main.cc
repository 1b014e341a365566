// kse: the command-line driver. Each subcommand lives in its own file and is listed once here.
#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"kse: statechart-based agent behaviors from liveness formulas to C++"};
  app.set_version_flag("--version", std::string("kse ") + KSE_VERSION);
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
