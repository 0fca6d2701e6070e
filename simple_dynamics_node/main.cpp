// simple_dynamics_node: the worked example of a third-party dynamics node (docs/writing-a-node.md),
// written against docs/protocol.md and the generated IDL types only.
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/CommandLine.hpp"
#include "app/TeardownBound.hpp"
#include "config/SettingsError.hpp"
#include "config/SettingsReader.hpp"
#include "model/ModelFactory.hpp"

namespace {
std::atomic<bool> gStop{false};
void onSignal(int) {
  gStop.store(true);
}
}  // namespace

int main(int argc, char** argv) {
  namespace sd = simple_dynamics;
  sd::app::CommandLine cl;
  if (const int code = sd::app::parseCommandLine(argc, argv, cl); code >= 0) return code;
  if (!cl.check.empty()) {
    try {
      const auto settings = sd::config::SettingsReader::fromFile(cl.check);
      const auto model = sd::model::makeModel(settings);
      std::cout << "simple_dynamics_node: " << cl.check << ": ok, " << model->bodies()
                << " car bodies\n";
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "simple_dynamics_node: error: " << e.what() << "\n";
      return 2;
    }
  }
  auto logger = spdlog::stderr_color_mt(cl.adapter.participant.nodeName);
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  spdlog::set_level(spdlog::level::from_str(cl.logLevel));
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    sd::app::TeardownBound teardown(std::chrono::seconds(10));  // outlives the adapter
    sd::dds::ProtocolAdapter adapter(cl.adapter);
    const int code = adapter.run(gStop);
    teardown.start(code);
    return code;
  } catch (const std::exception& e) {
    std::cerr << "simple_dynamics_node: error: " << e.what() << "\n";
    return 1;
  }
}
