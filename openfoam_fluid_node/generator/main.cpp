// openfoam_generate_case: writes the OpenFOAM case of a railcosim case (fluid.model: openfoam)
// into a folder (docs/openfoam.md "Case generator"). Exit 0, or 2 with one line naming the key.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/config/CaseDocument.hpp"
#include "common/config/CaseOverrides.hpp"
#include "common/config/ConfigError.hpp"
#include "openfoam_fluid_node/config/OpenFoamCaseReader.hpp"
#include "openfoam_fluid_node/generator/CaseGenerator.hpp"

int main(int argc, char** argv) {
  using namespace railcosim;
  CLI::App cli{"Writes the OpenFOAM case of a railcosim case with fluid.model: openfoam"};
  std::string casePath;
  std::string output;
  std::vector<std::string> overrides;
  bool check = false;
  cli.add_option("case", casePath, "the railcosim case (YAML)")->required();
  cli.add_option("--output", output, "folder of the OpenFOAM case");
  cli.add_option("--set", overrides, "override a case value, KEY.PATH=VALUE (repeatable)");
  cli.add_flag("--check", check, "validate and print the mesh summary only");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (output.empty() && !check) throw config::ConfigError("--output DIR is required");
    const auto base = config::CaseDocument::fromFile(casePath);
    const auto document =
        overrides.empty() ? base
                          : config::CaseDocument::fromText(
                                config::applyOverrides(base.text(), base.sourceName(), overrides),
                                casePath + " (with --set)");
    const openfoam::config::OpenFoamCase c = openfoam::config::readOpenFoamCase(document);
    const openfoam::generator::CaseGenerator generator(c);
    std::cout << "cells=" << (c.background_cells + c.car_cells) << "\n"
              << "background_cells=" << c.background_cells << "\n"
              << "car_cells=" << c.car_cells << "\n"
              << "processes=" << c.processes << "\n"
              << "tunnel_height_m=" << c.tunnel_height_m << "\n"
              << "span_m=" << c.span_m << "\n";
    if (check) return 0;
    generator.write(output);
    return 0;
  } catch (const config::ConfigError& e) {
    std::cerr << "openfoam_generate_case: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "openfoam_generate_case: error: " << e.what() << "\n";
    return 1;
  }
}
