#pragma once

#include <string>

namespace railcosim::conformance {

/// What the steps of ConformanceDriver's main session found, for its checks: each flag stays
/// true until a step fails it, and the detail then says where (the first failure is kept).
struct MainSessionChecks {
  bool allAnswered = true;    ///< answers-once: every request answered in time
  bool wellFormed = true;     ///< answer-form
  bool redoIdentical = true;  ///< redo-bit-identical
  bool channelsOk = true;     ///< accept-channels
  std::string answerDetail, formDetail, redoDetail, channelDetail;
};

}  // namespace railcosim::conformance
