#pragma once

#include <string>

namespace railcosim::dds {

/// Which thread of a solver node answers a sub-iteration (docs/decisions.md §9).
enum class AnswerThread {
  Listener,  ///< the DDS thread that delivers the sample (no hand-off; the default)
  Main,      ///< the node's main thread (one hand-off; DDS keeps receiving during advance())
};

/// "listener" | "main" -> AnswerThread; throws std::invalid_argument naming what is allowed.
AnswerThread parseAnswerThread(const std::string& text);
std::string toString(AnswerThread thread);

}  // namespace railcosim::dds
