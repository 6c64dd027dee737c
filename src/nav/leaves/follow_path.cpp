#include "leaf_support.hpp"

namespace p2p::nav::leaves {
namespace {

using bt::InputPort;
using bt::NodeStatus;

/// Follows {path} with the controller until the goal at its end is reached. A new path on
/// the port (replanning upstream in a PipelineSequence) is sent to the controller as a new
/// goal, as Nav2's FollowPath does. Blocked, no progress or any other end fails the leaf.
class FollowPath : public MotionAction {
 public:
  using MotionAction::MotionAction;

  static bt::PortsList providedPorts() {
    return {InputPort<Path>("path", "{path}", "The path to follow."),
            InputPort<std::string>("controller_id", "FollowPath",
                                   "Controller to use; FollowPath is the MPPI controller.")};
  }

  NodeStatus onRunning() override {
    auto path = getInput<Path>("path");
    if (path && !path->empty() && !samePath(*path, sent_)) {
      sent_ = *path;
      setMotion(services().follow(sent_, controllerId()));
    }
    return MotionAction::onRunning();
  }

 protected:
  bt::Expected<MotionId> startMotion() override {
    auto path = getInput<Path>("path");
    if (!path) return bt::Expected<MotionId>::failure(path.error());
    if (path->empty()) return bt::Expected<MotionId>::failure("the path is empty");
    sent_ = *path;
    return services().follow(sent_, controllerId());
  }

 private:
  std::string controllerId() const {
    return getInput<std::string>("controller_id").valueOr("FollowPath");
  }

  Path sent_;
};

}  // namespace

void registerFollowPath(bt::BehaviorTreeFactory& factory, const ServicesPtr& services) {
  factory.registerNodeType<FollowPath>(
      "FollowPath",
      "Drives along path to its end; RUNNING while moving, fails when blocked or not "
      "progressing.",
      services);
}

}  // namespace p2p::nav::leaves
