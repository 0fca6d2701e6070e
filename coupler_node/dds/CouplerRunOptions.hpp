#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/DdsSettings.hpp"

namespace railcosim::coupler::dds {

/// What the command line gives a coupled run besides the case's settings.
struct CouplerRunOptions {
  railcosim::dds::DdsSettings dds;
  std::string nodeName = "coupler";
  std::filesystem::path outputDir;
  std::string caseText;                ///< effective case (after extends and --set)
  std::string caseFile;                ///< as given on the command line
  bool progressBar = true;             ///< live progress line on the terminal, if there is one
  std::string casePath;                ///< absolute path of the case file (run.json, for a restart)
  std::vector<std::string> overrides;  ///< the --set of this invocation (run.json)
  std::string checkpointTag;           ///< the case hash (config::CaseFingerprint)
  bool restart = false;                ///< continue outputDir from a checkpoint
  std::optional<std::uint32_t> fromStep;  ///< restart from this step's checkpoint (else newest)
};

}  // namespace railcosim::coupler::dds
