#include "prompts_to_pavement/bt/leaves/sleep.hpp"

#include <chrono>

namespace p2p::bt {

PortsList Sleep::providedPorts() {
  return {InputPort<unsigned>("msec", "Milliseconds to wait")};
}

NodeStatus Sleep::onStart() {
  auto msec = getInput<unsigned>("msec");
  if (!msec) return NodeStatus::FAILURE;
  if (*msec == 0) return NodeStatus::SUCCESS;
  wake_at_ = clock().now() + std::chrono::milliseconds(*msec);
  return NodeStatus::RUNNING;
}

NodeStatus Sleep::onRunning() {
  return clock().now() >= wake_at_ ? NodeStatus::SUCCESS : NodeStatus::RUNNING;
}

}  // namespace p2p::bt
