// railcosim_forge: a participant that is not the run's coupler and publishes forged commands
// and inputs into a run's partition (issue #14): ABORT / FINISH on railcosim/control for a range
// of step numbers (plausible ones included, so that only the sender identity can tell them from
// the coupler's), and optionally zero loads / kinematics on the applied topics. It repeats them
// for a while (one step number every 5 ms), then prints how many readers each forged writer
// matched.
//
//   railcosim_forge --run-id ID --domain N [--action abort|finish|both] [--first-step A]
//                   [--last-step B] [--inputs] [--bodies K] [--dt S] [--for-s T]
//                   [--security DIR]
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "Railcosim.h"
#include "common/app/NodeOptions.hpp"
#include "common/config/ConfigError.hpp"
#include "common/dds/MessageConversion.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/TopicNames.hpp"
#include "common/dds/Writer.hpp"

namespace railcosim::testing {
namespace {

// One line in one write(2): Fast DDS's log thread writes to the same stream, and a line built
// from several << pieces could be split by its messages (the tests search for whole lines).
void say(const std::string& line) {
  std::cout.flush();
  const std::string text = line + "\n";
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

template <class T>
std::unique_ptr<dds::Writer<T>> tryWriter(dds::Participant& p, const char* topic) {
  try {
    return std::make_unique<dds::Writer<T>>(p, topic, dds::TopicKind::Control);
  } catch (const std::exception& e) {
    say(std::string("refused writer ") + topic + ": " + e.what());
    return nullptr;
  }
}

int forge(int argc, char** argv) {
  CLI::App cli{"publishes forged control and input samples into a run (a test tool)"};
  app::NodeOptions node;
  std::string action = "both";
  unsigned first = 0, last = 0, bodies = 2;
  double dt = 0.002, for_s = 3.0;
  bool inputs = false;
  app::addNodeOptions(cli, node, "forger", true);
  cli.add_option("--action", action, "abort | finish | both")->capture_default_str();
  cli.add_option("--first-step", first, "first step number forged")->capture_default_str();
  cli.add_option("--last-step", last, "last step number forged")->capture_default_str();
  cli.add_flag("--inputs", inputs, "also forge loads/applied and kinematics/applied");
  cli.add_option("--bodies", bodies, "bodies in forged inputs")->capture_default_str();
  cli.add_option("--dt", dt, "[s] step of forged inputs' times")->capture_default_str();
  cli.add_option("--for-s", for_s, "[s] how long to keep forging")->capture_default_str();
  CLI11_PARSE(cli, argc, argv);
  try {
    if (action != "abort" && action != "finish" && action != "both") {
      throw config::ConfigError("--action '" + action + "': allowed abort, finish, both");
    }
    if (last < first) last = first;
    const auto settings = app::toDdsSettings(node);
    dds::Participant participant(settings, node.name);
    auto control = tryWriter<msg::StepControl>(participant, dds::topic::kControl);
    std::unique_ptr<dds::Writer<msg::AeroLoads>> loads;
    std::unique_ptr<dds::Writer<msg::BodyKinematics>> kinematics;
    if (inputs) {
      loads = tryWriter<msg::AeroLoads>(participant, dds::topic::kLoadsApplied);
      kinematics = tryWriter<msg::BodyKinematics>(participant, dds::topic::kKinematicsApplied);
    }
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<long>(for_s * 1e3));
    unsigned long written = 0;
    int maxMatched = 0, maxLoadsMatched = 0;
    // One step number per round, cycling through first..last, every 5 ms.
    for (unsigned n = first; std::chrono::steady_clock::now() < until;
         n = n >= last ? first : n + 1) {
      {
        if (control) {
          for (const auto a : {msg::ABORT, msg::FINISH}) {
            if ((a == msg::ABORT && action == "finish") || (a == msg::FINISH && action == "abort"))
              continue;
            msg::StepControl c;
            c.header(dds::makeHeader(settings.runId, n, 0, n * dt));
            c.dt_s(dt);
            c.action(a);
            c.reason("forged by railcosim_forge");
            try {
              control->write(c);
              ++written;
            } catch (const std::exception&) {
            }
          }
          maxMatched = std::max(maxMatched, control->matchedReaders());
        }
        if (loads) maxLoadsMatched = std::max(maxLoadsMatched, loads->matchedReaders());
        if (loads && kinematics) {
          const auto h = dds::makeHeader(settings.runId, n, 0, (n + 1) * dt);
          try {
            loads->write(dds::toMessage(core::LoadSet(bodies), h));
            kinematics->write(dds::toMessage(core::KinematicsSet(bodies), h));
            written += 2;
          } catch (const std::exception&) {
          }
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    say("forged samples written: " + std::to_string(written));
    say("control readers matched: " + std::to_string(maxMatched));
    if (loads) say("loads readers matched: " + std::to_string(maxLoadsMatched));
    return 0;
  } catch (const config::ConfigError& e) {
    std::cerr << "railcosim_forge: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "railcosim_forge: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace
}  // namespace railcosim::testing

int main(int argc, char** argv) {
  return railcosim::testing::forge(argc, argv);
}
