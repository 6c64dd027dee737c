#pragma once

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "prompts_to_pavement/nav/services.hpp"

namespace p2p::nav::testing {

/// A scripted Services: answers come from public fields, every call is recorded, motions
/// stay running until a test finishes them with finishMotion().
class FakeServices : public Services {
 public:
  PlanResult plan(const Pose2D& goal, const std::string& planner_id) override {
    planned_goals.push_back(goal);
    planner_ids.push_back(planner_id);
    return plan_result;
  }
  bool isPathValid(const Path& path) override {
    validated_paths.push_back(path);
    return path_valid;
  }

  MotionId follow(const Path& path, const std::string& controller_id) override {
    followed_paths.push_back(path);
    controller_ids.push_back(controller_id);
    return startMotion();
  }
  MotionId drive(const DriveRequest& request) override {
    drive_requests.push_back(request);
    return startMotion();
  }
  MotionId wait(double duration_s) override {
    wait_durations.push_back(duration_s);
    return startMotion();
  }
  MotionState motionState(MotionId id) const override {
    auto it = motions.find(id);
    return it == motions.end() ? MotionState{MotionStatus::unknown, "unknown id"} : it->second;
  }
  void cancelMotion(MotionId id) override {
    cancelled.push_back(id);
    if (id == current_motion && motions[id].status == MotionStatus::running) {
      motions[id] = {MotionStatus::cancelled, "cancelled"};
    }
  }
  void stop() override {
    ++stop_count;
    if (current_motion != kNoMotion && motions[current_motion].status == MotionStatus::running) {
      motions[current_motion] = {MotionStatus::cancelled, "stopped"};
    }
  }

  void clearCostmap() override { ++clear_count; }
  void clearGlobalCostmap() override { ++global_clear_count; }
  void clearLocalCostmap() override { ++local_clear_count; }
  void setLanePolicy(LanePolicy policy) override { lane_policy = policy; }
  LanePolicy lanePolicy() const override { return lane_policy; }
  void setSpeedLimit(double speed_m_s) override {
    speed_limit = speed_m_s > 0.0 ? std::optional<double>(speed_m_s) : std::nullopt;
  }
  std::optional<double> speedLimit() const override { return speed_limit; }

  std::optional<LaneInfo> currentLane() const override { return current_lane; }
  std::optional<std::string> resolveLane(const std::string& lane) const override {
    auto it = lane_names.find(lane);
    if (it == lane_names.end()) return std::nullopt;
    return it->second;
  }
  std::optional<LaneClearance> isLaneClear(const std::string& lane, double ahead_m, double behind_m,
                                           double time_needed_s) const override {
    lane_clear_queries.push_back({lane, ahead_m, behind_m, time_needed_s});
    auto it = lane_clear.find(lane);
    if (it == lane_clear.end()) return std::nullopt;
    return it->second;
  }
  std::vector<perception::Track> tracks() const override { return tracked; }
  bool isObstacleAhead(double distance_m) const override {
    obstacle_queries.push_back(distance_m);
    return obstacle_distance_m.has_value() && *obstacle_distance_m <= distance_m;
  }
  std::optional<Pose2D> lanePoseAhead(const std::string& lane, double ahead_m) const override {
    lane_pose_queries.push_back({lane, ahead_m, 0.0});
    if (!resolveLane(lane) && lane != "shoulder") return std::nullopt;
    return Pose2D{current_pose.x + ahead_m, lane_y.count(lane) ? lane_y.at(lane) : 0.0, 0.0};
  }

  std::optional<LaneBlockage> laneBlockage(const std::string& lane, double from_m,
                                           double to_m) const override {
    lane_blockage_queries.push_back({lane, from_m, to_m});
    const auto it = blockages.find(lane);
    if (it == blockages.end() || it->second.near_m < from_m || it->second.near_m > to_m) {
      return std::nullopt;
    }
    return it->second;
  }

  std::optional<double> laneSeenFree(const std::string& lane, double from_m,
                                     double to_m) const override {
    if (!resolveLane(lane)) return std::nullopt;
    return std::clamp(seen_free_m, from_m, to_m);
  }

  Pose2D pose() const override { return current_pose; }
  Velocity velocity() const override { return current_velocity; }
  std::optional<Pose2D> goal() const override { return navigation_goal; }

  void requestOperator(const std::string& message) override {
    operator_request = OperatorRequest{message, time_s};
    stop();
  }
  std::optional<OperatorRequest> operatorRequest() const override { return operator_request; }

  double now() const override { return time_s; }

  /// Ends the current motion with `status`.
  void finishMotion(MotionStatus status, const std::string& message = "") {
    motions[current_motion] = {status, message};
  }
  MotionStatus currentStatus() const { return motionState(current_motion).status; }

  struct LaneQuery {
    std::string lane;
    double a = 0.0;
    double b = 0.0;
    double c = 0.0;
  };

  PlanResult plan_result;
  bool path_valid = true;
  LanePolicy lane_policy = LanePolicy::keep_lane;
  std::optional<double> speed_limit;
  std::optional<LaneInfo> current_lane;
  std::map<std::string, std::string> lane_names;    ///< name given to a leaf -> lane id
  std::map<std::string, LaneClearance> lane_clear;  ///< lane id -> answer
  std::vector<perception::Track> tracked;
  std::map<std::string, double> lane_y;  ///< lane name -> y of lanePoseAhead
  std::optional<double> obstacle_distance_m;
  std::map<std::string, LaneBlockage> blockages;  ///< lane id -> what laneBlockage sees there
  double seen_free_m = 1000.0;                    ///< what laneSeenFree sees of every lane
  Pose2D current_pose;
  Velocity current_velocity;
  std::optional<Pose2D> navigation_goal;
  std::optional<OperatorRequest> operator_request;
  double time_s = 0.0;

  std::vector<Pose2D> planned_goals;
  std::vector<std::string> planner_ids;
  std::vector<Path> validated_paths;
  std::vector<Path> followed_paths;
  std::vector<std::string> controller_ids;
  std::vector<DriveRequest> drive_requests;
  std::vector<double> wait_durations;
  std::vector<MotionId> cancelled;
  mutable std::vector<LaneQuery> lane_clear_queries;
  mutable std::vector<double> obstacle_queries;
  mutable std::vector<LaneQuery> lane_pose_queries;
  mutable std::vector<LaneQuery> lane_blockage_queries;
  int stop_count = 0;
  int clear_count = 0;
  int global_clear_count = 0;
  int local_clear_count = 0;
  MotionId current_motion = kNoMotion;
  std::map<MotionId, MotionState> motions;

 private:
  MotionId startMotion() {
    if (current_motion != kNoMotion && motions[current_motion].status == MotionStatus::running) {
      motions[current_motion] = {MotionStatus::preempted, "preempted"};
    }
    current_motion = next_id_++;
    motions[current_motion] = {MotionStatus::running, ""};
    return current_motion;
  }

  MotionId next_id_ = 1;
};

}  // namespace p2p::nav::testing
