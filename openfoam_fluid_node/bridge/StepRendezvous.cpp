#include "openfoam_fluid_node/bridge/StepRendezvous.hpp"

#include <stdexcept>

namespace railcosim::openfoam::bridge {

void StepRendezvous::post(BridgeCommand command) {
  std::lock_guard<std::mutex> lock(mutex_);
  command_ = std::move(command);
  commandReady_ = true;
  loadsReady_ = false;
  checkpointReady_ = false;
  changed_.notify_all();
}

TimeFolderCheckpoint StepRendezvous::awaitCheckpoint() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!changed_.wait_for(lock, timeout_,
                         [this] { return checkpointReady_ || closed_ || abandoned_; })) {
    throw std::runtime_error(
        "openfoam_fluid_node: the OpenFOAM solver did not write the checkpoint within " +
        std::to_string(timeout_.count() / 1000) + " s");
  }
  if (!checkpointReady_) {
    throw std::runtime_error(
        "openfoam_fluid_node: the OpenFOAM solver ended while writing the checkpoint (see its "
        "log)");
  }
  checkpointReady_ = false;
  return checkpoint_;
}

void StepRendezvous::awaitAnswer(std::vector<double>& loads, std::vector<double>& probes) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!changed_.wait_for(lock, timeout_, [this] { return loadsReady_ || closed_ || abandoned_; })) {
    throw std::runtime_error(
        "openfoam_fluid_node: the OpenFOAM solver did not finish the step "
        "within " +
        std::to_string(timeout_.count() / 1000) + " s");
  }
  if (!loadsReady_) {
    throw std::runtime_error(
        "openfoam_fluid_node: the OpenFOAM solver ended within the step (see its log)");
  }
  loadsReady_ = false;
  loads = loads_;
  probes = probes_;
}

void StepRendezvous::close(int exitCode, const std::string& reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  exitCode_ = exitCode;
  closeReason_ = reason;
  changed_.notify_all();
}

void StepRendezvous::abandon() {
  std::lock_guard<std::mutex> lock(mutex_);
  abandoned_ = true;
  changed_.notify_all();
}

BridgeCommand StepRendezvous::take() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!changed_.wait_for(lock, timeout_, [this] { return commandReady_ || closed_; })) {
    throw std::runtime_error("openfoam_fluid_node: no command from the coupler within " +
                             std::to_string(timeout_.count() / 1000) + " s");
  }
  if (commandReady_) {
    commandReady_ = false;
    return command_;
  }
  BridgeCommand end;
  end.kind = exitCode_ == 0 ? BridgeCommand::Kind::Finish : BridgeCommand::Kind::Abort;
  end.reason = closeReason_;
  return end;
}

void StepRendezvous::answer(std::vector<double> loads, std::vector<double> probes) {
  std::lock_guard<std::mutex> lock(mutex_);
  loads_ = std::move(loads);
  probes_ = std::move(probes);
  loadsReady_ = true;
  changed_.notify_all();
}

void StepRendezvous::answerCheckpoint(TimeFolderCheckpoint result) {
  std::lock_guard<std::mutex> lock(mutex_);
  checkpoint_ = std::move(result);
  checkpointReady_ = true;
  changed_.notify_all();
}

}  // namespace railcosim::openfoam::bridge
