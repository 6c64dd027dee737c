#include "prompts_to_pavement/ros/trigger_policy.hpp"

#include <utility>

namespace p2p::ros_nodes {

namespace {

constexpr std::string_view kUnavailable = " unavailable";
constexpr std::string_view kServers[] = {"planner_server", "controller_server"};

}  // namespace

std::optional<std::string> instructionRefusal(std::string_view instruction,
                                              const TriggerLimits& limits) {
  if (instruction.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    return std::string("the instruction is empty; send e.g. 'data: \"pull over and stop\"'");
  }
  if (instruction.size() > limits.max_instruction_chars) {
    return "the instruction has " + std::to_string(instruction.size()) +
           " characters; the limit is " + std::to_string(limits.max_instruction_chars);
  }
  return std::nullopt;
}

std::optional<std::string> failureSizeRefusal(std::size_t bytes, const TriggerLimits& limits) {
  if (bytes <= limits.max_failure_bytes) return std::nullopt;
  return "the failure report has " + std::to_string(bytes) + " bytes; the limit is " +
         std::to_string(limits.max_failure_bytes);
}

std::string serverUnavailableReason(std::string_view server) {
  return std::string(server) + std::string(kUnavailable);
}

bool isServerUnavailable(std::string_view reason) {
  for (const std::string_view server : kServers) {
    if (reason.find(serverUnavailableReason(server)) != std::string_view::npos) return true;
  }
  return false;
}

const char* toString(Admission admission) {
  switch (admission) {
    case Admission::run:
      return "run";
    case Admission::follow_up:
      return "follow_up";
    case Admission::superseded:
      return "superseded";
    case Admission::rate_limited:
      return "rate_limited";
    case Admission::budget_spent:
      return "budget_spent";
    case Admission::budget_spent_again:
      return "budget_spent_again";
  }
  return "unknown";
}

IncidentGate::IncidentGate(TriggerLimits limits, repair::BudgetSettings budget)
    : limits_(std::move(limits)), budget_(budget) {}

bool IncidentGate::admitRate(double now_s) {
  while (!arrivals_s_.empty() && arrivals_s_.front() <= now_s - limits_.window_s) {
    arrivals_s_.pop_front();
  }
  if (static_cast<int>(arrivals_s_.size()) >= limits_.max_arrivals_per_window) return false;
  arrivals_s_.push_back(now_s);
  return true;
}

Admission IncidentGate::offerFailure(const Incident& incident, double now_s) {
  if (budget_.runsLeftFor(incident) == 0) {
    if (operator_asked_) return Admission::budget_spent_again;
    operator_asked_ = true;
    return Admission::budget_spent;
  }
  if (running_ && follow_up_ == Kind::instruction) return Admission::superseded;
  if (!admitRate(now_s)) return Admission::rate_limited;
  if (!running_) {
    startRun(Kind::failure, incident);
    return Admission::run;
  }
  follow_up_ = Kind::failure;
  follow_up_incident_ = incident;
  return Admission::follow_up;
}

Admission IncidentGate::offerInstruction(double now_s) {
  if (!admitRate(now_s)) return Admission::rate_limited;
  if (!running_) {
    startRun(Kind::instruction, std::nullopt);
    return Admission::run;
  }
  follow_up_ = Kind::instruction;
  follow_up_incident_.reset();
  return Admission::follow_up;
}

void IncidentGate::startRun(Kind kind, const std::optional<Incident>& incident) {
  running_ = true;
  running_kind_ = kind;
  if (kind != Kind::failure) return;
  if (!budget_.sameIncident(*incident)) operator_asked_ = false;
  budget_.enter(*incident);
}

std::optional<IncidentGate::Kind> IncidentGate::finishRun(int pipeline_runs) {
  if (running_kind_ == Kind::failure) budget_.spend(pipeline_runs);
  running_ = false;
  running_kind_.reset();
  if (!follow_up_) return std::nullopt;
  const Kind kind = *follow_up_;
  follow_up_.reset();
  startRun(kind, follow_up_incident_);
  follow_up_incident_.reset();
  return kind;
}

void IncidentGate::reset() {
  budget_.reset();
  operator_asked_ = false;
}

}  // namespace p2p::ros_nodes
