#include "prompts_to_pavement/sim/step_gate.hpp"

#include <algorithm>

namespace p2p::sim {

StepGate::StepGate(const std::vector<std::string>& expected) {
  for (const std::string& node : expected) participants_[node] = Participant{};
}

void StepGate::report(const StepReport& report) {
  Participant& participant = participants_[report.node];
  participant.reported = true;
  participant.released = false;
  participant.next_due = report.next_due;
  participant.command_stamp = report.command_stamp;
}

void StepGate::onCommand(SimNanos stamp) {
  latest_command_ = std::max(latest_command_, stamp);
}

std::vector<std::string> StepGate::waitingFor(SimNanos now) const {
  std::vector<std::string> nodes;
  for (const auto& [node, participant] : participants_) {
    if (participant.released) continue;
    const bool due = participant.next_due != 0 && participant.next_due <= now;
    const bool command_missing =
        participant.command_stamp > std::max(latest_command_, participant.given_up_command);
    if (!participant.reported || due || command_missing) nodes.push_back(node);
  }
  return nodes;
}

void StepGate::release(const std::string& node) {
  Participant& participant = participants_[node];
  participant.released = true;
  participant.given_up_command = participant.command_stamp;
}

}  // namespace p2p::sim
