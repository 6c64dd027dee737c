#include "prompts_to_pavement/repair/failure_context.hpp"

#include "prompts_to_pavement/nav/grounded_context.hpp"

namespace p2p::repair {

nlohmann::json poseJson(const geometry::Pose2D& pose) {
  return {{"x", pose.x}, {"y", pose.y}, {"yaw", pose.yaw}};
}

nlohmann::json FailureContext::toJson() const {
  nlohmann::json json = {{"tree_id", tree_id},      {"failed_node_path", failed_node_path},
                         {"reason", reason},        {"goal", poseJson(goal)},
                         {"pose", poseJson(pose)},  {"stamp_s", stamp_s},
                         {"blackboard", blackboard}};
  if (!grounded.is_null()) json["grounded"] = grounded;
  return json;
}

NodePathAndReason splitFailureReason(const std::string& root_failure_reason) {
  const auto separator = root_failure_reason.find(": ");
  if (separator == std::string::npos) return {"", root_failure_reason};
  return {root_failure_reason.substr(0, separator), root_failure_reason.substr(separator + 2)};
}

void ground(FailureContext& context, const nav::RoadPerception& perception) {
  context.grounded = nav::groundedContext(perception, context.pose, context.reason);
}

nlohmann::json instructionOnlyContext() {
  return {{"reason", "operator instruction"}};
}

}  // namespace p2p::repair
