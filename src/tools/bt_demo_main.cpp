// Loads Nav2's navigate_to_pose_w_replanning_and_recovery tree, ticks it against scripted
// leaves on a simulated 10 Hz clock and prints every status transition. The controller
// fails twice, so the recovery branch runs, then reaches the goal.
//
// Usage: p2p_bt_demo [tree.xml]
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/bt/logger.hpp"

namespace {

using p2p::bt::NodeStatus;

/// A leaf that replays a fixed list of replies (the last one repeats), one per tick.
class ScriptedLeaf : public p2p::bt::StatefulActionNode {
 public:
  ScriptedLeaf(const std::string& name, const p2p::bt::NodeConfig& config,
               std::vector<NodeStatus> replies)
      : StatefulActionNode(name, config), replies_(std::move(replies)) {}

  NodeStatus onStart() override { return next(); }
  NodeStatus onRunning() override { return next(); }
  void onHalted() override { std::cout << "    (" << name() << " halted)\n"; }

 private:
  NodeStatus next() {
    const NodeStatus reply = replies_[std::min(index_, replies_.size() - 1)];
    ++index_;
    return reply;
  }
  std::vector<NodeStatus> replies_;
  std::size_t index_ = 0;
};

void registerLeaf(p2p::bt::BehaviorTreeFactory& factory, const std::string& id,
                  p2p::bt::NodeType type, p2p::bt::PortsList ports,
                  std::vector<NodeStatus> replies) {
  p2p::bt::NodeManifest manifest;
  manifest.id = id;
  manifest.type = type;
  manifest.description = "Scripted stand-in for Nav2's " + id;
  manifest.ports = std::move(ports);
  p2p::bt::setDefaultChildrenRange(manifest);
  factory.registerBuilder(std::move(manifest),
                          [replies](const std::string& name, const p2p::bt::NodeConfig& config) {
                            return std::make_unique<ScriptedLeaf>(name, config, replies);
                          });
}

}  // namespace

int main(int argc, char** argv) {
  using p2p::bt::InputPort;
  using p2p::bt::NodeType;
  using p2p::bt::OutputPort;
  const std::string path =
      argc > 1 ? argv[1]
               : std::string(P2P_SOURCE_DIR) +
                     "/test/trees/nav2_navigate_to_pose_w_replanning_and_recovery.xml";
  const NodeStatus S = NodeStatus::SUCCESS;
  const NodeStatus F = NodeStatus::FAILURE;
  const NodeStatus R = NodeStatus::RUNNING;

  p2p::bt::BehaviorTreeFactory factory;
  auto clock = std::make_shared<p2p::bt::FakeClock>();
  factory.setClock(clock);
  registerLeaf(factory, "ComputePathToPose", NodeType::Action,
               {InputPort<std::vector<double>>("goal", "Destination: x;y;yaw"),
                OutputPort<std::string>("path", "Planned path"),
                InputPort<std::string>("planner_id", "GridBased", "Planner plugin")},
               {S});
  registerLeaf(factory, "FollowPath", NodeType::Action,
               {InputPort<std::string>("path", "Path to follow"),
                InputPort<std::string>("controller_id", "FollowPath", "Controller plugin")},
               {F, F, R, R, R, S});
  registerLeaf(factory, "GoalUpdated", NodeType::Condition, {}, {F});
  registerLeaf(factory, "ClearEntireCostmap", NodeType::Action,
               {InputPort<std::string>("service_name", "Costmap clearing service")}, {S});
  registerLeaf(factory, "Spin", NodeType::Action,
               {InputPort<double>("spin_dist", 1.57, "Angle in rad")}, {R, S});
  registerLeaf(factory, "Wait", NodeType::Action,
               {InputPort<double>("wait_duration", 1.0, "Seconds")}, {R, S});
  registerLeaf(factory, "BackUp", NodeType::Action,
               {InputPort<double>("backup_dist", 0.15, "Metres"),
                InputPort<double>("backup_speed", 0.025, "m/s")},
               {R, S});

  auto tree = factory.createTreeFromFile(path);
  if (!tree.ok()) {
    std::cerr << "cannot load " << path << ":\n" << tree.errorText();
    return 1;
  }
  (void)tree->rootBlackboard()->set("goal", std::vector<double>{120.0, -1.75, 0.0});
  std::cout << "Loaded " << path << " (" << tree->nodeCount() << " nodes)\n"
            << tree->toText(false) << "\nTransitions:\n";
  tree->addLogger(std::make_shared<p2p::bt::ConsoleLogger>());

  NodeStatus status = NodeStatus::RUNNING;
  for (int tick = 0; tick < 100 && status == NodeStatus::RUNNING; ++tick) {
    status = tree->tickOnce();
    clock->advance(std::chrono::milliseconds(100));
  }
  std::cout << "\nFinal state:\n" << tree->toText() << "Result: " << toString(status) << "\n";
  return status == NodeStatus::SUCCESS ? 0 : 1;
}
