// sinkhole-calc: the thesis's analytical models on the command line, with unit strings.
//   sinkhole-calc permeability --dp "0.96 mm" --porosity 0.38 [--json]
// Each subcommand is one cmd_*.cpp file; bad input exits with status 2 and one message on stderr.
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"

#ifndef SINKHOLE_VERSION
#define SINKHOLE_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  using namespace sinkhole::calc;
  CLI::App app{"sinkhole-calc: analytical models of sand and water loss through pipe defects "
               "(Tang, Mechanisms of Soil Erosion due to Defective Sewer Pipes). Values take a "
               "number and a unit in one argument, e.g. --dp \"0.96 mm\"."};
  app.set_version_flag("--version", std::string("sinkhole-calc ") + SINKHOLE_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  bool json = false;
  app.add_flag("--json", json, "print one JSON object (SI numbers, plus a \"units\" object)");

  auto& regs = registry();
  std::sort(regs.begin(), regs.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::unique_ptr<Subcommand>> commands;
  for (const auto& reg : regs) {
    commands.push_back(std::make_unique<Subcommand>(app.add_subcommand(reg.name, reg.description)));
    reg.setup(*commands.back());
  }

  // The global options take no value, so the first word that is not an option names the
  // subcommand; an unknown one is reported by name (CLI11 would only say one is required).
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    const bool known = std::any_of(regs.begin(), regs.end(), [&](const auto& r) { return r.name == word; });
    if (!known) {
      std::string names;
      for (const auto& r : regs) names += (names.empty() ? "" : ", ") + r.name;
      std::cerr << "sinkhole-calc: unknown subcommand '" << word << "' (known: " << names << ")\n";
      return 2;
    }
    break;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "sinkhole-calc: " << e.what() << '\n';
    return 2;
  }
  for (auto& cmd : commands) {
    if (!cmd->app().parsed()) continue;
    try {
      Output out;
      cmd->run(out);
      out.print(std::cout, json);
      return 0;
    } catch (const sinkhole::Error& e) {
      std::cerr << "sinkhole-calc " << cmd->app().get_name() << ": " << e.what() << '\n';
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "sinkhole-calc " << cmd->app().get_name() << ": internal error: " << e.what() << '\n';
      return 3;
    }
  }
  return 2;
}
