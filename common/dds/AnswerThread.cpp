#include "common/dds/AnswerThread.hpp"

#include <stdexcept>

namespace railcosim::dds {

AnswerThread parseAnswerThread(const std::string& text) {
  if (text == "listener") return AnswerThread::Listener;
  if (text == "main") return AnswerThread::Main;
  throw std::invalid_argument("'" + text + "': allowed listener, main");
}

std::string toString(AnswerThread thread) {
  return thread == AnswerThread::Main ? "main" : "listener";
}

}  // namespace railcosim::dds
