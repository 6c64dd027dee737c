#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace p2p::sim {

/// Sim time in integer nanoseconds, as ROS stamps carry it: due times compare exactly.
using SimNanos = std::int64_t;

/// A node's word to the simulator in lockstep: it has done its work for the current state.
struct StepReport {
  std::string node;
  /// The simulator steps past this time only after the node's next report; 0: it no longer
  /// waits for the node.
  SimNanos next_due = 0;
  /// The newest command the node sent (0: none): no step before a command this fresh is in.
  SimNanos command_stamp = 0;
};

/// When the simulator may take its next step in lockstep: a node that reports is waited for
/// once sim time reaches its due time, until it reports again, and its newest command must
/// have arrived before the step that would use it. So a node's cycle happens at every sim
/// time it asks for, however long it takes in wall time, and what it commands for a state
/// is applied to that state. The simulator alone measures wall time and releases a node
/// that is gone or stuck (release()).
class StepGate {
 public:
  /// `expected`: nodes waited for before the first step, until each has reported once.
  explicit StepGate(const std::vector<std::string>& expected = {});

  void report(const StepReport& report);
  /// A command reached the simulator, stamped `stamp`.
  void onCommand(SimNanos stamp);
  /// The nodes the step from sim time `now` waits for, by name; empty: step.
  std::vector<std::string> waitingFor(SimNanos now) const;
  /// Stops waiting for `node` until it reports again, and for the command it last reported
  /// for good (a message lost on the way must not hold every later step).
  void release(const std::string& node);

 private:
  struct Participant {
    bool reported = false;
    bool released = false;
    SimNanos next_due = 0;
    SimNanos command_stamp = 0;
    SimNanos given_up_command = 0;  ///< commands this old are not waited for
  };
  std::map<std::string, Participant> participants_;
  SimNanos latest_command_ = 0;
};

}  // namespace p2p::sim
