#pragma once

#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "common/app/ReportErrors.hpp"
#include "common/app/SolverNodeMain.hpp"
#include "common/config/CaseDocument.hpp"
#include "coupler_node/config/WholeCaseCheck.hpp"
#include "examples/verification/VerificationConfigReader.hpp"

namespace railcosim::verification {

/// The main of both verification nodes: node options, `--check CASE`, else the DDS role.
/// Role is core::FluidModel or core::DynamicsModel, Model the concrete model built from the
/// case's `verification` section.
template <class Role, class Model>
int runVerificationNode(int argc, char** argv, const std::string& description,
                        const std::string& defaultName) {
  CLI::App cli{description};
  app::NodeOptions node;
  std::string check;
  app::addNodeOptions(cli, node, defaultName, false);
  app::addSolverNodeOptions(cli, node);
  cli.add_option("--check", check,
                 "validate the case (its verification section and every other section) and exit");
  CLI11_PARSE(cli, argc, argv);
  const auto factory = [](const std::string& text, const std::string& name) {
    return std::make_unique<Model>(readVerificationSettings(text, name));
  };
  if (!check.empty()) {
    // Every error of the check is a user error (exit 2).
    return app::reportErrors(
        node.name,
        [&] {
          const auto doc = config::CaseDocument::fromFile(check);
          factory(doc.text(), check);
          // The whole case, as coupler_node --check reads it (docs/case-format.md).
          coupler::config::WholeCaseCheck::run(doc, {coupler::config::WholeCaseCheck::kUnknown,
                                                     coupler::config::WholeCaseCheck::kUnknown});
          return 0;
        },
        app::kConfigErrorExit);
  }
  return app::runSolverNode<Role>(node, factory);
}

}  // namespace railcosim::verification
