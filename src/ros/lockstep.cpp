#include "prompts_to_pavement/ros/lockstep.hpp"

#include <chrono>
#include <stdexcept>

#include "prompts_to_pavement/StepReport.h"

namespace p2p::ros_nodes {

bool lockstepEnabled() {
  bool enabled = false;
  ros::param::get(kLockstepParam, enabled);
  return enabled;
}

bool awaitWall(const std::function<bool()>& arrived, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (!arrived()) {
    if (!ros::ok() || ros::WallTime::now() > deadline) return false;
    ros::WallDuration(0.001).sleep();
  }
  return true;
}

StepReporter::StepReporter(ros::NodeHandle nh) : nh_(nh), lockstep_(lockstepEnabled()) {}

void StepReporter::commanded(const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stamp > command_stamp_) command_stamp_ = stamp;
}

void StepReporter::report(const ros::Time& next_due) {
  if (!lockstep_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!client_.isValid()) {
    client_ = nh_.serviceClient<prompts_to_pavement::StepReport>(kStepReportService,
                                                                 /*persistent=*/true);
  }
  prompts_to_pavement::StepReport report;
  report.request.node = ros::this_node::getName();
  report.request.next_due = next_due;
  report.request.command_stamp = command_stamp_;
  if (!client_.call(report)) {
    // The sim is not up yet or has restarted: a new connection for the next report.
    client_ = ros::ServiceClient();
    ROS_WARN_THROTTLE(5.0, "lockstep: %s is not reachable; the sim does not wait for %s",
                      nh_.resolveName(kStepReportService).c_str(),
                      ros::this_node::getName().c_str());
  }
}

ClockHold::ClockHold(StepReporter& reporter, double keepalive_s) : reporter_(reporter) {
  if (!reporter_.lockstep()) return;
  const ros::Time held_at = ros::Time::now();
  reporter_.report(held_at);
  keepalive_ = std::thread([this, held_at, keepalive_s] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::duration<double>(keepalive_s),
                           [this] { return released_; })) {
      reporter_.report(held_at);
    }
  });
}

ClockHold::~ClockHold() {
  if (!keepalive_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    released_ = true;
  }
  wake_.notify_all();
  keepalive_.join();
  reporter_.report(ros::Time(0));
}

LockstepCycle::LockstepCycle(ros::NodeHandle nh, double rate_hz) : reporter_(nh) {
  if (rate_hz <= 0.0) {
    throw std::runtime_error("a cycle rate must be > 0 Hz, got " + std::to_string(rate_hz));
  }
  period_ = ros::Duration(1.0 / rate_hz);
}

void LockstepCycle::start(const ros::Time& first_due) {
  due_ = first_due;
  if (first_due > ros::Time::now()) reporter_.report(first_due);
}

bool LockstepCycle::wait(const std::function<bool()>& wake) {
  while (ros::ok() && ros::Time::now() < due_) {
    if (wake && wake()) break;
    ros::WallDuration(0.001).sleep();
  }
  return ros::ok();
}

void LockstepCycle::done() {
  due_ += period_;
  // Behind in wall time (only without lockstep): the next cycle now, not a burst of them.
  const ros::Time now = ros::Time::now();
  if (due_ < now) due_ = now;
  reporter_.report(due_);
}

void LockstepCycle::idle() {
  reporter_.report(ros::Time(0));
}

}  // namespace p2p::ros_nodes
