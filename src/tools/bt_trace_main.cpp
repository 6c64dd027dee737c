// Prints the trace of one case of the BehaviorTree.CPP conformance pack in the pack's
// format, so that a case can be compared with its expected trace by hand.
//
// Usage: p2p_bt_trace [--once] [--real-time] CASE.xml
//   --once       tick with Tree::tickOnce() (compare with expected_once/ where it exists)
//                instead of Tree::tickExactlyOnce() (expected/)
//   --real-time  sleep `period` ms between steps instead of advancing a simulated clock
#include <iostream>
#include <string>

#include "../bt/conformance/trace_harness.hpp"

int main(int argc, char** argv) {
  using p2p::bt::conformance::TickMode;
  using p2p::bt::conformance::TimeSource;
  TickMode mode = TickMode::kExactlyOnce;
  TimeSource time = TimeSource::kSimulated;
  std::string case_path;
  for (int index = 1; index < argc; ++index) {
    const std::string argument = argv[index];
    if (argument == "--once") {
      mode = TickMode::kOnce;
    } else if (argument == "--real-time") {
      time = TimeSource::kRealTime;
    } else if (!argument.empty() && argument.front() != '-' && case_path.empty()) {
      case_path = argument;
    } else {
      std::cerr << "unexpected argument '" << argument << "'\n";
      case_path.clear();
      break;
    }
  }
  if (case_path.empty()) {
    std::cerr << "usage: p2p_bt_trace [--once] [--real-time] CASE.xml\n";
    return 2;
  }
  std::cout << p2p::bt::conformance::runCase(case_path, mode, time, std::cerr);
  return 0;
}
