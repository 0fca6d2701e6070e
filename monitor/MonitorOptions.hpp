#pragma once

#include <string>
#include <vector>

#include "common/dds/DdsSettings.hpp"

namespace railcosim::monitor {

/// The subcommand of the command line (the Command that runs is made from it in main).
enum class CommandKind { Nodes, Topics, Echo, Hz, Top };

/// The parsed command line of railcosim-monitor (docs/monitor.md); validate() before use.
struct MonitorOptions {
  CommandKind command = CommandKind::Nodes;
  std::string runId = "*";  ///< run id, or a pattern with * and ? ("*" = every run)
  int domain = 0;
  std::string transport = "shm";
  std::string discoveryServer = "127.0.0.1:11811";
  std::string profiles;
  std::string name;  ///< own node name on railcosim/status; empty = monitor-<pid>
  std::string logLevel = "warn";
  double duration_s = 0.0;  ///< stop after this long; 0 = no limit
  long count = 0;           ///< stop after N samples (echo) or reports (others); 0 = no limit
  double timeout_s = 30.0;  ///< give up if nothing arrives for this long; 0 = wait forever
  double window_s = 1.0;    ///< nodes, topics, hz: length of one report window
  double refresh_s = 0.5;   ///< top: refresh period
  bool once = false;        ///< top: one snapshot, then exit
  std::string topic;        ///< echo, hz
  std::vector<std::string> fields;   ///< echo --field
  std::string security;              ///< DDS-Security folder (make_security.sh); empty = plain
  std::string identity = "monitor";  ///< identity in that folder
};

/// Throws UsageError naming the option, the value and what is allowed.
void validate(const MonitorOptions& options);

/// The participant settings of a validated command line.
dds::DdsSettings toDdsSettings(const MonitorOptions& options);

std::string toString(CommandKind command);

}  // namespace railcosim::monitor
