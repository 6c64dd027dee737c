#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include <ros/ros.h>

namespace p2p::ros_nodes {

/// The global parameter that switches lockstep on for the whole graph (launch/sim.launch).
inline constexpr char kLockstepParam[] = "/lockstep";
/// The sim's service that lockstep participants report to (srv/StepReport).
inline constexpr char kStepReportService[] = "sim/step_report";

/// Whether /lockstep is set (false when it is not).
bool lockstepEnabled();

/// Polls `arrived` until it holds or `timeout_s` wall seconds pass (sim time stands still in
/// lockstep while a node works); true when it held. The sim publishes a state's /odom, /tf
/// and /scan before its /clock, but on other connections: a node that wakes on the clock
/// waits here for the state it is about to act on.
bool awaitWall(const std::function<bool()>& arrived, double timeout_s);

/// A lockstep participant's reports to the sim (srv/StepReport on /sim/step_report): when
/// its next work is due and the newest command it sent. The report is a service call: once
/// it returns the sim knows, so whatever the node does next (an action feedback, a swap)
/// cannot overtake it. Without /lockstep it reports nothing. Safe to call from several
/// threads.
class StepReporter {
 public:
  explicit StepReporter(ros::NodeHandle nh);

  bool lockstep() const { return lockstep_; }
  /// A command was published stamped `stamp`; the next report tells the sim to wait for it.
  void commanded(const ros::Time& stamp);
  /// The sim steps past `next_due` only after this node's next report (now: it waits from
  /// its current time; zero: it no longer waits for this node).
  void report(const ros::Time& next_due);

 private:
  ros::NodeHandle nh_;
  bool lockstep_ = false;
  std::mutex mutex_;
  ros::Time command_stamp_;
  ros::ServiceClient client_;
};

/// Holds the sim's clock at the current time while a node works for longer than a step (the
/// trigger's agents and verification, seconds to minutes of wall time). The sim releases a
/// node that has not reported for its lockstep timeout, as one that hangs or is gone, so the
/// hold repeats its report every `keepalive_s` wall seconds: the clock stands still for as
/// long as the work takes, and a node that dies mid-work still lets it go after the timeout.
/// The destructor reports that the sim need not wait any more. Without /lockstep it does
/// nothing.
class ClockHold {
 public:
  explicit ClockHold(StepReporter& reporter, double keepalive_s = 1.0);
  ~ClockHold();
  ClockHold(const ClockHold&) = delete;
  ClockHold& operator=(const ClockHold&) = delete;

 private:
  StepReporter& reporter_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool released_ = false;
  std::thread keepalive_;
};

/// A node's periodic loop on sim time. With /lockstep each cycle is reported to the sim,
/// which holds its clock at the cycle's due time until the report comes, so the cycle runs
/// at every sim time it is due however long it takes in wall time, and the commands it sent
/// are applied before the sim moves on. Without lockstep it is a plain rate on sim time.
class LockstepCycle {
 public:
  LockstepCycle(ros::NodeHandle nh, double rate_hz);

  bool lockstep() const { return reporter_.lockstep(); }
  /// The first cycle is due at `first_due` (now or later; later is reported to the sim).
  void start(const ros::Time& first_due);
  /// Sleeps until the cycle is due, or until `wake` (polled) returns true. False on shutdown.
  bool wait(const std::function<bool()>& wake = {});
  /// A command was published stamped `stamp`; the next report tells the sim to wait for it.
  void commanded(const ros::Time& stamp) { reporter_.commanded(stamp); }
  /// Reports this cycle done: the next one is due a period later, and the sim may run on
  /// to that time.
  void done();
  /// Reports that the sim need not wait for this node until its next start().
  void idle();

 private:
  StepReporter reporter_;
  ros::Duration period_;
  ros::Time due_;
};

}  // namespace p2p::ros_nodes
