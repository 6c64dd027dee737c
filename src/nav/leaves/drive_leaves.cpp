// Wait, BackUp, DriveOnHeading: timed and straight motion primitives, as Nav2's behavior
// server offers them.
#include <cmath>

#include "leaf_support.hpp"

namespace p2p::nav::leaves {
namespace {

using bt::Expected;
using bt::InputPort;

/// Holds the car stopped for wait_duration seconds.
class Wait : public MotionAction {
 public:
  using MotionAction::MotionAction;

  static bt::PortsList providedPorts() {
    return {InputPort<double>("wait_duration", 1.0, "Seconds to wait, stopped.").range(0.0, 600.0)};
  }

 protected:
  Expected<MotionId> startMotion() override {
    auto duration = getInput<double>("wait_duration");
    if (!duration) return Expected<MotionId>::failure(duration.error());
    return services().wait(*duration);
  }
};

/// A straight drive whose distance and speed come from the named ports; `direction` is +1
/// forward, -1 backward, whatever sign the speed port holds.
class StraightDrive : public MotionAction {
 public:
  using MotionAction::MotionAction;

 protected:
  Expected<MotionId> startStraightDrive(const char* distance_port, const char* speed_port,
                                        double direction) {
    auto distance = getInput<double>(distance_port);
    auto speed = getInput<double>(speed_port);
    auto allowance = getInput<double>("time_allowance");
    if (!distance) return Expected<MotionId>::failure(distance.error());
    if (!speed) return Expected<MotionId>::failure(speed.error());
    if (!allowance) return Expected<MotionId>::failure(allowance.error());
    return services().drive({*distance, direction * std::abs(*speed), *allowance});
  }
};

/// Reverses backup_dist metres straight back at backup_speed.
class BackUp : public StraightDrive {
 public:
  using StraightDrive::StraightDrive;

  static bt::PortsList providedPorts() {
    return {InputPort<double>("backup_dist", 0.5, "Distance to reverse, metres.").range(0.05, 20.0),
            InputPort<double>("backup_speed", 0.5, "Reversing speed, m/s.").range(0.05, 3.0),
            InputPort<double>("time_allowance", 10.0, "Seconds before the leaf gives up.")
                .range(0.5, 120.0)};
  }

 protected:
  Expected<MotionId> startMotion() override {
    return startStraightDrive("backup_dist", "backup_speed", -1.0);
  }
};

/// Drives dist_to_travel metres along the heading the car has when it starts.
class DriveOnHeading : public StraightDrive {
 public:
  using StraightDrive::StraightDrive;

  static bt::PortsList providedPorts() {
    return {
        InputPort<double>("dist_to_travel", 1.0, "Distance to drive, metres.").range(0.05, 200.0),
        InputPort<double>("speed", 1.0, "Speed, m/s.").range(0.05, 12.0),
        InputPort<double>("time_allowance", 20.0, "Seconds before the leaf gives up.")
            .range(0.5, 300.0)};
  }

 protected:
  Expected<MotionId> startMotion() override {
    return startStraightDrive("dist_to_travel", "speed", 1.0);
  }
};

}  // namespace

void registerDriveLeaves(bt::BehaviorTreeFactory& factory, const ServicesPtr& services) {
  factory.registerNodeType<Wait>("Wait", "Keeps the car stopped for wait_duration seconds.",
                                 services);
  factory.registerNodeType<BackUp>(
      "BackUp",
      "Reverses straight back by backup_dist; fails when something is behind the car or time "
      "runs out.",
      services);
  factory.registerNodeType<DriveOnHeading>(
      "DriveOnHeading",
      "Drives straight ahead by dist_to_travel; fails when something is in the way or time runs "
      "out.",
      services);
}

}  // namespace p2p::nav::leaves
