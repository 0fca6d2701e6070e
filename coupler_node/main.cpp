// coupler_node: owns the case and the time loop of a coupled run (docs/protocol.md).
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <sstream>

#include <spdlog/spdlog.h>

#include "common/app/ExitWatchdog.hpp"
#include "common/app/NodeOptions.hpp"
#include "common/config/CaseDocument.hpp"
#include "common/config/CaseFingerprint.hpp"
#include "common/config/CaseOverrides.hpp"
#include "common/config/ConfigError.hpp"
#include "common/dds/DdsError.hpp"
#include "coupler_node/app/CommandLine.hpp"
#include "coupler_node/config/CouplerConfigReader.hpp"
#include "coupler_node/config/WholeCaseCheck.hpp"
#include "coupler_node/dds/CouplerApp.hpp"

namespace {

using namespace railcosim;

std::string generatedRunId() {
  std::random_device rd;
  std::ostringstream os;
  os << "run-"
     << std::chrono::duration_cast<std::chrono::seconds>(
            std::chrono::system_clock::now().time_since_epoch())
            .count()
     << "-" << std::hex << (rd() & 0xffffffu);
  return os.str();
}

/// The case file with the --set overrides applied.
config::CaseDocument effectiveCase(const coupler::app::CommandLine& cl) {
  const auto base = config::CaseDocument::fromFile(cl.casePath);
  const std::string text = config::applyOverrides(base.text(), base.sourceName(), cl.overrides);
  return cl.overrides.empty() ? base
                              : config::CaseDocument::fromText(text, cl.casePath + " (with --set)");
}

/// The coupler's settings, named after the case's absolute path.
coupler::core::CouplerSettings readSettings(const config::CaseDocument& document,
                                            const std::string& casePath) {
  coupler::core::CouplerSettings settings = coupler::config::readCouplerSettings(document);
  settings.caseName = std::filesystem::absolute(casePath).lexically_normal().string();
  // Nodes resolve the files a case names against this path, sent as CaseDescription.case_name
  // (string<256>): a longer one could not be sent whole.
  if (settings.caseName.size() > 250) {
    throw config::ConfigError(casePath + ": the case's absolute path has " +
                              std::to_string(settings.caseName.size()) +
                              " characters; allowed: at most 250 (it is sent to the nodes, "
                              "which resolve the files the case names against it)");
  }
  return settings;
}

/// --check: validates the whole case and prints the roles and launch commands it needs.
int printCheck(const config::CaseDocument& document, const coupler::core::CouplerSettings& settings,
               const coupler::app::CommandLine& cl) {
  const auto sections =
      coupler::config::WholeCaseCheck::run(document, {cl.fluidCommand, cl.dynamicsCommand});
  std::string checked;
  for (const auto& s : sections) checked += (checked.empty() ? "" : ",") + s;
  std::cout << "roles=" << (settings.needsFluid() ? "fluid,dynamics" : "dynamics") << "\n"
            << "fluid_command=" << settings.fluidCommand << "\n"
            << "fluid_default=" << coupler::config::WholeCaseCheck::defaultFluidProgram(document)
            << "\n"
            << "dynamics_command=" << settings.dynamicsCommand << "\n"
            << "bodies=" << settings.bodies.size() << "\n"
            << "steps=" << settings.steps() << "\n"
            << "mode=" << coupler::core::toString(settings.mode) << "\n"
            << "node_sections_checked=" << checked << "\n";
  return 0;
}

/// --restart: the results folder continued (it is the output) and a case that differs from the
/// run's saved case.yaml in `extendable` keys only.
void checkRestart(coupler::app::CommandLine& cl, const config::CaseFingerprint& fingerprint,
                  const std::set<std::string>& extendable) {
  if (!cl.output.empty() &&
      std::filesystem::path(cl.output) != std::filesystem::path(cl.restartDir)) {
    throw config::ConfigError("--restart " + cl.restartDir + " continues that folder; --output " +
                              cl.output + " must be left out");
  }
  cl.output = cl.restartDir;
  const auto saved = std::filesystem::path(cl.restartDir) / "case.yaml";
  std::ifstream in(saved);
  if (!in) {
    throw config::ConfigError("--restart " + cl.restartDir +
                              ": no case.yaml there (not a results folder of a run)");
  }
  std::ostringstream savedText;
  savedText << in.rdbuf();
  const config::CaseFingerprint before(savedText.str(), saved.string());
  const auto changed = before.differences(fingerprint, extendable);
  if (!changed.empty()) {
    std::string list;
    for (const auto& c : changed) list += (list.empty() ? "" : ", ") + c;
    throw config::ConfigError("--restart " + cl.restartDir + ": the case differs from the run's (" +
                              saved.string() + ") in " + list +
                              "; a restart may change run.t_end_s only");
  }
}

/// The results folder: --output, else results/<case>-<run id>; a new run refuses a non-empty
/// one unless --force.
std::filesystem::path outputFolder(coupler::app::CommandLine& cl) {
  if (cl.output.empty()) {
    cl.output =
        "results/" + std::filesystem::path(cl.casePath).stem().string() + "-" + cl.node.runId;
  }
  const std::filesystem::path outDir(cl.output);
  if (cl.restartDir.empty() && std::filesystem::exists(outDir) &&
      !std::filesystem::is_empty(outDir) && !cl.force) {
    throw config::ConfigError("--output " + cl.output +
                              ": folder exists and is not empty; choose another or pass --force");
  }
  return outDir;
}

/// Sets up and runs the coupled run; throws on a setup error.
int runCoupler(coupler::app::CommandLine& cl) {
  app::setupLogging(cl.node.name, cl.node.logLevel);
  const auto document = effectiveCase(cl);
  coupler::core::CouplerSettings settings = readSettings(document, cl.casePath);
  if (cl.check) return printCheck(document, settings, cl);
  if (cl.node.runId.empty()) cl.node.runId = generatedRunId();
  if (cl.node.identity.empty()) cl.node.identity = "coupler";
  const dds::DdsSettings ddsSettings = app::toDdsSettings(cl.node);
  // The case's identity for checkpoints: every key but run.t_end_s (a restart may extend).
  const std::set<std::string> extendable = {"run.t_end_s"};
  const config::CaseFingerprint fingerprint(document.text(), document.sourceName());
  if (cl.fromStep && cl.restartDir.empty()) {
    throw config::ConfigError("--from-step needs --restart RESULTS_DIR");
  }
  if (!cl.restartDir.empty()) checkRestart(cl, fingerprint, extendable);
  const std::filesystem::path outDir = outputFolder(cl);
  coupler::dds::CouplerRunOptions options;
  options.dds = ddsSettings;
  options.nodeName = cl.node.name;
  options.outputDir = outDir;
  options.caseText = document.text();
  options.caseFile = cl.casePath;
  options.progressBar = !cl.noProgress;
  options.casePath = settings.caseName;
  options.overrides = cl.overrides;
  options.checkpointTag = fingerprint.hash(extendable);
  options.restart = !cl.restartDir.empty();
  options.fromStep = cl.fromStep;
  app::ExitWatchdog teardown("coupler_node");  // destroyed after the coupler's DDS endpoints
  coupler::dds::CouplerApp coupler(std::move(settings), std::move(options));
  const int code = coupler.run(app::installStopSignals());
  teardown.arm(code);  // run.json and the results are closed: the teardown is bounded
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  coupler::app::CommandLine cl;
  if (const int code = coupler::app::parseCommandLine(argc, argv, cl); code >= 0) return code;
  try {
    return runCoupler(cl);
  } catch (const config::ConfigError& e) {
    std::cerr << "coupler_node: error: " << e.what() << "\n";
    return static_cast<int>(coupler::dds::CouplerExit::ConfigError);
  } catch (const dds::DdsError& e) {
    std::cerr << "coupler_node: error: " << e.what() << "\n";
    return static_cast<int>(coupler::dds::CouplerExit::Aborted);
  } catch (const std::exception& e) {
    std::cerr << "coupler_node: error: " << e.what() << "\n";
    return static_cast<int>(coupler::dds::CouplerExit::Aborted);
  }
}
