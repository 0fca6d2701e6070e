// openfoam_restart_point: prints where the OpenFOAM run of openfoam_fluid_node starts
// (docs/restart.md): `restart=0`, or `restart=1`, `step=N` and `start_time=NAME` (the checked
// checkpoint time folder) with check_s= (seconds to check it), or `error=ONE LINE` (the run
// then cannot restart from it). Exit 0;
// 2 for a bad option, 5 when no case arrives.
//
//   openfoam_restart_point --foam-case DIR --run-id ID [node options of openfoam_fluid_node]
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/app/NodeOptions.hpp"
#include "common/app/ReportErrors.hpp"
#include "openfoam_fluid_node/restart/RestartPoint.hpp"

int main(int argc, char** argv) {
  using namespace railcosim;
  CLI::App cli{"openfoam_restart_point: the time folder a restarted OpenFOAM node starts from"};
  app::NodeOptions node;
  app::addNodeOptions(cli, node, "fluid", true);
  app::addSolverNodeOptions(cli, node);
  std::string foamCase;
  cli.add_option("--foam-case", foamCase, "the OpenFOAM case folder")->required();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  return app::reportErrors(
      "openfoam_restart_point",
      [&] {
        app::setupLogging(node.name + "-restart-point", "warn");
        app::NodeOptions withRole = node;
        if (withRole.identity.empty()) withRole.identity = "fluid";
        openfoam::restart::RestartPoint::Options o;
        o.dds = app::toDdsSettings(withRole);
        o.nodeName = node.name;
        o.checkpointDir = node.checkpointDir;
        o.foamCase = foamCase;
        o.timeout = std::chrono::milliseconds(static_cast<long>(node.startupTimeout_s * 1e3));
        const openfoam::restart::RestartPoint::Result point =
            openfoam::restart::RestartPoint(o).find();
        std::cout << "restart=" << (point.restart ? 1 : 0) << "\n";
        if (point.restart) {
          std::cout << "step=" << point.step << "\n";
          if (point.error.empty()) {
            std::cout << "start_time=" << point.timeName << "\n"
                      << "check_s=" << point.check_s << "\n";
          } else {
            std::cout << "error=" << point.error << "\n";
          }
        }
        return 0;
      },
      5);
}
