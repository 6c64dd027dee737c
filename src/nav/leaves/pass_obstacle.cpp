// PassObstacle: the planned pass around what blocks the car's lane.
#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "leaf_support.hpp"
#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/nav/pass_allowance.hpp"

namespace p2p::nav::leaves {
namespace {

using bt::Expected;
using bt::InputPort;
using bt::NodeStatus;
using geometry::Vec2;

/// Seconds between replans while passing, as the baseline tree's RateController.
constexpr double kReplanPeriod_s = 1.0;
/// The return point moves further only when what is seen pushes it by more than this.
constexpr double kTargetUpdate_m = 1.0;
/// The pass ends (and hands the car over while it keeps moving) once the return point is
/// this close ahead.
constexpr double kHandover_m = 6.0;
/// The blockage is searched for from this far behind the car's reference point, so that
/// an obstacle beside the car still counts while it passes.
constexpr double kLookBehind_m = 30.0;
/// Free road the car needs after returning to pull out again: a blockage that begins closer
/// than this beyond the return point is passed in the same pass.
constexpr double kPullOutRoom_m = 20.0;
/// The pass first aims at the centre of the pass lane this far beyond the blockage's far
/// end, so that the car keeps a lane's width from it alongside, then at the return point.
constexpr double kBesideBeyond_m = 2.0;
/// ... and at least this far beyond where it begins, so that a thin blockage (a barrier) is
/// passed in the pass lane rather than cut across right behind it.
constexpr double kBesideMin_m = 10.0;
/// What the pass is assumed to average from standstill, and the margin on its duration:
/// traffic in the pass lane that reaches the pass within that time makes it wait.
constexpr double kPassSpeed_m_s = 4.0;
constexpr double kPassTimeMargin_s = 3.0;
/// Tracks closing slower than this are not traffic for the pass.
constexpr double kClosingSpeed_m_s = 1.0;
/// Returns in the pass lane this close to the blockage's extent along the road belong to it.
constexpr double kBlockageMargin_m = 1.0;
/// Where no path leads to the pass lane's centre beside the blockage (a blockage standing
/// at an angle, its corner in the pass lane), the pass aims beside it further out, in steps
/// of this much.
constexpr double kBesideShiftStep_m = 0.2;
/// The car looks past the blockage from this close to the pass lane's edge (its reference
/// point; its LiDAR is further out), and goes no further until it has seen enough of the
/// pass lane.
constexpr double kPeekInsideEdge_m = 0.15;
/// The braking assumed when the car stops to look: how far out it drifts meanwhile.
constexpr double kPeekBraking_m_s2 = 2.0;
/// The blockage this close ahead of the car's reference point is beside its front bumper.
constexpr double kBesideAhead_m = 4.0;
/// What stopping and backing into the own lane takes, from its edge or beyond it.
constexpr double kBackOutSeconds = 6.0;
/// The lowest speed whose stopping distance counts as just before the blockage.
constexpr double kLookingSpeed_m_s = 1.5;
/// The way back into the own lane when traffic comes before the car has left it: reversing
/// this far along the lane while the offset blends out.
constexpr double kRetreat_m = 10.0;
constexpr double kRetreatPathSpacing_m = 0.5;
/// A blockage whose track moves along our direction at least this fast, and whose rear has
/// moved on so fast over kDrivesOffConfirm_s, drives off.
constexpr double kDrivesOff_m_s = 1.0;
constexpr double kDrivesOffConfirm_s = 1.0;
/// The least speed the car must gain on a blockage that drives off to overtake it at all.
constexpr double kOvertakeMin_m_s = 1.0;
/// Falling back behind a blockage that drives off, the car returns to its own lane this far
/// behind the blockage's rear, and no nearer ahead than the lattice's lane change needs.
constexpr double kFallBackGap_m = 6.0;
constexpr double kFallBackMinAhead_m = 22.0;
/// The shortest return gap (the port's minimum) the goal may cut the return point to.
constexpr double kMinReturnGap_m = 8.0;

/// Passes the blockage of the car's own lane through `lane` and returns to the own lane
/// behind it: plans a path under the current lane policy to the centre of the pass lane
/// just beyond the blockage's far end, then on to the own lane `return_gap` beyond it,
/// follows it, and replans each second from what the sensors
/// now see (a long vehicle's far end shows only once the car is beside it, and the return
/// point moves with it). Until the car's front is beside the blockage:
/// - the pass lane must be clear from the car to the return point, returns of the blockage
///   itself aside, and no track may come toward the car that reaches the pass before it is
///   done. While it is not, or no path leads around yet (traffic marked in the costmap),
///   the car waits stopped in its lane and looks again each second; if it is already
///   partly out of its lane, it first backs into it;
/// - the car moves out to just short of the pass lane's edge (kPeekInsideEdge_m) to look
///   past the blockage, and on toward it only while it sees the pass lane free for as far
///   as traffic at `unseen_speed` comes while it backs out (kBackOutSeconds); it goes beside
///   the blockage only when it sees the pass lane free for as far as such traffic comes
///   during the whole pass: what the sensors do not see is not clear.
/// All waiting together lasts at most `wait_timeout` seconds, then the leaf fails.
/// The return point never lies beyond the navigation goal (while the goal leaves
/// kMinReturnGap_m beyond the blockage).
/// The pass watches its blockage: once the blockage's track drives off along our direction,
/// the pass goes on only while it can be completed (the car overtaking at the cruise speed,
/// back in its own lane return_gap ahead of the blockage) within nav::passAllowance of the
/// blockage's perceived length and return_gap, counting what the car has driven in lanes of
/// the other direction so far, and before the goal. Otherwise it falls back: the car brakes,
/// lets the blockage go ahead and returns to its own lane behind it (kFallBackGap_m), following
/// it; SUCCESS once it is centred there, the blockage being traffic ahead now.
/// SUCCESS once the car is back in its own lane near the return point (or ahead of a blockage
/// that drives on); the motion goes on until the next one replaces it, so the car does not
/// brake at the handover.
class PassObstacle : public MotionAction {
 public:
  using MotionAction::MotionAction;

  static bt::PortsList providedPorts() {
    return {InputPort<std::string>("lane", "overtaking",
                                   "Lane to pass in: a lane id of the road map (e.g. oncoming), "
                                   "left / right of the current lane, or overtaking: the one "
                                   "beside it toward the oncoming lanes. The lane policy must "
                                   "allow it."),
            InputPort<double>("return_gap", kPassReturnGap_m,
                              "Road length beyond the blockage's far end at which the car is "
                              "back in its own lane, m.")
                .range(8.0, 60.0),
            InputPort<double>("assumed_length", 12.0,
                              "Length assumed for the blockage beyond its first return until "
                              "its far end is seen, m.")
                .range(0.0, 40.0),
            InputPort<double>("look_ahead", 60.0, "How far ahead the blockage may begin, m.")
                .range(5.0, 150.0),
            InputPort<double>("wait_timeout", 60.0,
                              "Seconds to wait, stopped, for the pass lane to clear and come "
                              "into view before failing.")
                .range(0.0, 600.0),
            InputPort<double>("unseen_speed", 10.0,
                              "Speed assumed for traffic in the pass lane beyond what the "
                              "sensors see, m/s: the car goes beside the blockage only once it "
                              "sees the pass lane free as far as such traffic comes during the "
                              "pass; 0 trusts what is not seen.")
                .range(0.0, 30.0)};
  }

  NodeStatus onRunning() override {
    countWrongWay();
    const MotionState state = services().motionState(motion());
    if (falling_back_for_) return fallBack(state);
    if (auto why = passOutrunByItsBlockage()) {
      falling_back_for_ = *why;
      next_replan_s_ = services().now();
      return fallBack(state);
    }
    if (retreating_for_) {
      if (state.status == MotionStatus::running) return NodeStatus::RUNNING;
      if (state.status != MotionStatus::succeeded) return statusOf(*this, state);
      const std::string why = *retreating_for_;
      retreating_for_.reset();
      return startWaiting(why);
    }
    if (waiting_for_) {
      if (state.status == MotionStatus::succeeded) {
        return fail(*this, "still waiting after " + bt::convertToString(wait_timeout_s_) +
                               " s: " + *waiting_for_);
      }
      if (state.status != MotionStatus::running) return statusOf(*this, state);
      if (services().now() < next_replan_s_) return NodeStatus::RUNNING;
      next_replan_s_ = services().now() + kReplanPeriod_s;
      if (auto unclear = passLaneUnclear(); unclear && offsetTowardPass() > side_over_line_m_) {
        return startRetreat(*unclear);
      }
      waiting_for_ = whyNotPassing();
      if (!waiting_for_) setMotion(services().follow(path_, "FollowPath"));
      return NodeStatus::RUNNING;
    }
    if (state.status != MotionStatus::running) return statusOf(*this, state);
    const auto lane = services().currentLane();
    const bool in_own_lane = lane && lane->id == own_lane_;
    if (!in_own_lane) left_own_lane_ = true;
    if (!committed_) committed_ = besideTheBlockage();
    if (!committed_) {
      if (auto unclear = passLaneUnclear()) {
        return offsetTowardPass() > side_over_line_m_ ? startRetreat(*unclear)
                                                      : startWaiting(*unclear);
      }
      if (auto unseen = viewTooShortToGoOn()) return startWaiting(*unseen);
    }
    updateTarget();
    if (!returning_ && aheadOf(beside_) <= kHandover_m) {
      returning_ = true;
      target_moved_ = true;
    }
    if (returning_ && left_own_lane_ && in_own_lane &&
        std::abs(lane->offset_from_center_m) <= lane->in_lane_tolerance_m &&
        (aheadOf(target_) <= kHandover_m || passedTheBlockageDrivingOn())) {
      return NodeStatus::SUCCESS;
    }
    if (services().now() >= next_replan_s_ || target_moved_) {
      const PlanResult plan = planPass();
      next_replan_s_ = services().now() + kReplanPeriod_s;
      target_moved_ = false;
      // A failed replan keeps the car on the last path: the controller still stops for
      // what it sees, and the next replan may succeed from further on.
      if (plan.ok()) {
        path_ = plan.path;
        setMotion(services().follow(path_, "FollowPath"));
      }
    }
    return NodeStatus::RUNNING;
  }

 protected:
  Expected<MotionId> startMotion() override {
    auto lane = getInput<std::string>("lane");
    auto gap = getInput<double>("return_gap");
    auto assumed = getInput<double>("assumed_length");
    auto look_ahead = getInput<double>("look_ahead");
    auto timeout = getInput<double>("wait_timeout");
    auto unseen_speed = getInput<double>("unseen_speed");
    if (!lane) return Expected<MotionId>::failure(lane.error());
    if (!gap) return Expected<MotionId>::failure(gap.error());
    if (!assumed) return Expected<MotionId>::failure(assumed.error());
    if (!look_ahead) return Expected<MotionId>::failure(look_ahead.error());
    if (!timeout) return Expected<MotionId>::failure(timeout.error());
    if (!unseen_speed) return Expected<MotionId>::failure(unseen_speed.error());
    return_gap_m_ = *gap;
    unseen_speed_m_s_ = *unseen_speed;
    assumed_length_m_ = *assumed;
    wait_timeout_s_ = *timeout;
    wait_deadline_s_ = services().now() + *timeout;
    left_own_lane_ = false;
    committed_ = false;
    target_moved_ = false;
    waiting_for_.reset();
    retreating_for_.reset();
    falling_back_for_.reset();
    fall_back_ = FallBack::starting;
    rear_samples_.clear();
    blockage_drives_off_ = false;
    wrong_way_m_ = 0.0;
    last_pose_ = services().pose();
    look_ahead_m_ = *look_ahead;

    const auto own = services().currentLane();
    if (!own) return Expected<MotionId>::failure("the car is not in a lane, so nothing to pass");
    if (own->is_oncoming) {
      return Expected<MotionId>::failure("the car is in the oncoming lane " + own->id +
                                         "; return to a lane of our direction first");
    }
    own_lane_ = own->id;
    own_lane_width_m_ = own->width_m;
    side_over_line_m_ = own->side_over_line_offset_m;
    beside_shift_m_ = 0.0;
    const auto pass_lane = services().resolveLane(*lane);
    if (!pass_lane) return Expected<MotionId>::failure("no lane '" + *lane + "' beside the car");
    if (*pass_lane == own_lane_) {
      return Expected<MotionId>::failure("lane '" + *lane + "' is the car's own lane " + own_lane_);
    }
    pass_lane_ = *pass_lane;
    placePassLane();
    const auto blockage = blockageAhead(0.0, *look_ahead);
    if (!blockage) {
      return Expected<MotionId>::failure("nothing blocks lane " + own_lane_ + " within " +
                                         bt::convertToString(*look_ahead) + " m ahead");
    }
    const double return_m = returnAhead(*blockage);
    const auto target = services().lanePoseAhead(own_lane_, return_m);
    if (!target) {
      return Expected<MotionId>::failure("the return point " + bt::convertToString(return_m) +
                                         " m ahead lies beyond the road's end");
    }
    target_ = *target;
    const auto beside = services().lanePoseAhead(pass_lane_, besideAhead(*blockage));
    if (!beside) {
      return Expected<MotionId>::failure("lane " + pass_lane_ + " ends before the blockage does");
    }
    beside_ = *beside;
    returning_ = false;
    next_replan_s_ = services().now() + kReplanPeriod_s;
    waiting_for_ = whyNotPassing();
    if (!waiting_for_) return services().follow(path_, "FollowPath");
    if (wait_timeout_s_ <= 0.0) return Expected<MotionId>::failure(*waiting_for_);
    return services().wait(wait_timeout_s_);
  }

 private:
  double farEnd(const LaneBlockage& blockage) const {
    return std::max(blockage.far_m, blockage.near_m + assumed_length_m_);
  }

  /// The blockage of the own lane that begins between `from_m` and `to_m`, with its far end
  /// (the length assumed where it is not seen) taking in the blockages after it that leave
  /// no room to return and pull out again (unless they drive away: traffic ahead, which the
  /// car returns behind).
  std::optional<LaneBlockage> blockageAhead(double from_m, double to_m) const {
    const auto first = services().laneBlockage(own_lane_, from_m, to_m);
    if (!first) return std::nullopt;
    double far_end = farEnd(*first);
    double look_from = far_end + kBlockageMargin_m;
    while (const auto next = services().laneBlockage(own_lane_, look_from,
                                                     far_end + return_gap_m_ + kPullOutRoom_m)) {
      look_from = next->far_m + kBlockageMargin_m;
      if (drivesAway(*next)) continue;
      far_end = std::max(far_end + kBlockageMargin_m, farEnd(*next));
      look_from = std::max(look_from, far_end + kBlockageMargin_m);
    }
    return LaneBlockage{first->lane, first->near_m, far_end};
  }

  /// How far ahead the pass first aims, in the pass lane's centre beside `blockage`.
  static double besideAhead(const LaneBlockage& blockage) {
    return std::max(blockage.far_m + kBesideBeyond_m, blockage.near_m + kBesideMin_m);
  }

  /// Whether a track in the own lane over `blockage` moves on along our direction faster
  /// than the pass goes.
  bool drivesAway(const LaneBlockage& blockage) const {
    return blockageSpeed(blockage).value_or(0.0) >= kPassSpeed_m_s;
  }

  /// The speed along our direction of the fastest track of the own lane over `blockage`;
  /// nullopt when no track covers it.
  std::optional<double> blockageSpeed(const LaneBlockage& blockage) const {
    const auto track = blockageTrack(blockage);
    if (!track) return std::nullopt;
    return track->velocity.dot(ourHeading());
  }

  /// The tracks of the own lane over `blockage`.
  std::vector<perception::Track> blockageTracks(const LaneBlockage& blockage) const {
    std::vector<perception::Track> over;
    for (const perception::Track& track : services().tracks()) {
      if (track.lane != own_lane_) continue;
      const double centre = aheadOf({track.position.x(), track.position.y(), 0.0});
      if (centre + 0.5 * track.length_m >= blockage.near_m - kBlockageMargin_m &&
          centre - 0.5 * track.length_m <= blockage.far_m + kBlockageMargin_m) {
        over.push_back(track);
      }
    }
    return over;
  }

  /// The track of the own lane over `blockage` that moves fastest along our direction.
  std::optional<perception::Track> blockageTrack(const LaneBlockage& blockage) const {
    const Vec2 heading = ourHeading();
    std::optional<perception::Track> fastest;
    for (const perception::Track& track : blockageTracks(blockage)) {
      if (!fastest || track.velocity.dot(heading) > fastest->velocity.dot(heading)) {
        fastest = track;
      }
    }
    return fastest;
  }

  /// Our direction of travel at the car, from the own lane.
  Vec2 ourHeading() const {
    const auto along = services().lanePoseAhead(own_lane_, 0.0);
    return geometry::headingVector(along ? along->yaw : services().pose().yaw);
  }

  /// How fast the first return of the blockage (its rear, as the LiDAR sees it) has moved
  /// along our direction over the last kDrivesOffConfirm_s or more; nullopt until that long
  /// or while it is not seen. A standing truck's track grows toward its far end as more of it
  /// comes into view, and its returns beside the car come and go at grazing angles, which
  /// moves its centre and gives it a speed; its first return stays where it is.
  std::optional<double> rearSpeed(const LaneBlockage& seen) {
    const auto rear = services().lanePoseAhead(own_lane_, seen.near_m);
    if (!rear) return std::nullopt;
    const double now = services().now();
    rear_samples_.push_back({now, geometry::position(*rear)});
    while (rear_samples_.size() > 2 && now - rear_samples_[1].time_s >= kDrivesOffConfirm_s) {
      rear_samples_.pop_front();
    }
    const RearSample& first = rear_samples_.front();
    if (now - first.time_s < kDrivesOffConfirm_s) return std::nullopt;
    return (rear_samples_.back().position - first.position).dot(ourHeading()) /
           (now - first.time_s);
  }

  /// How far ahead the car returns to its own lane behind `blockage`: return_gap beyond its
  /// far end, but not beyond the goal where the goal leaves kMinReturnGap_m.
  double returnAhead(const LaneBlockage& blockage) const {
    const double wanted = blockage.far_m + return_gap_m_;
    const auto goal = services().goal();
    if (!goal) return wanted;
    const double goal_ahead = aheadOf(*goal);
    return goal_ahead >= blockage.far_m + kMinReturnGap_m ? std::min(wanted, goal_ahead) : wanted;
  }

  /// Adds what the car drove since the last tick with its reference point in a lane of the
  /// other direction, as the runner counts it.
  void countWrongWay() {
    const Pose2D now = services().pose();
    const auto lane = services().currentLane();
    if (lane && lane->is_oncoming) {
      wrong_way_m_ += (geometry::position(now) - geometry::position(last_pose_)).norm();
    }
    last_pose_ = now;
  }

  /// Why the pass falls back behind its blockage, which drives off: completing it would
  /// take the car further in lanes of the other direction than nav::passAllowance lets it,
  /// or beyond the goal. nullopt while the blockage stands (or has not driven off for
  /// kDrivesOffConfirm_s), while the pass can still be completed so, and once the car's
  /// front is past the blockage's.
  std::optional<std::string> passOutrunByItsBlockage() {
    const auto blockage = blockageAhead(-kLookBehind_m, std::max(aheadOf(target_), look_ahead_m_));
    const auto seen_rear = services().laneBlockage(own_lane_, -kLookBehind_m, look_ahead_m_);
    const auto track_speed = blockage ? blockageSpeed(*blockage) : std::nullopt;
    if (!seen_rear || !track_speed || *track_speed < kDrivesOff_m_s) {
      rear_samples_.clear();
      return std::nullopt;
    }
    const auto speed = rearSpeed(*seen_rear);
    if (!speed || *speed < kDrivesOff_m_s) return std::nullopt;
    blockage_drives_off_ = true;
    // Returning ahead of it already, or the car's front level with the blockage's front as
    // seen or past it: completing is shorter than falling back around all of it.
    const auto seen = services().laneBlockage(own_lane_, -kLookBehind_m, aheadOf(target_));
    if (returning_ || (seen && seen->far_m <= kBesideAhead_m)) return std::nullopt;
    const double length_m = blockage->far_m - blockage->near_m;
    const double allowance_m = passAllowance(length_m, return_gap_m_);
    const double gain_m = std::max(0.0, returnAhead(*blockage));
    const double overtake_m_s = kCruiseSpeed_m_s - *speed;
    const auto about = [](double value) { return bt::convertToString(std::round(value)); };
    std::string why = "the blockage drives off at " +
                      bt::convertToString(std::round(*speed * 10.0) / 10.0) + " m/s";
    if (overtake_m_s < kOvertakeMin_m_s) {
      return why + ", too fast to overtake at the cruise speed; falling back behind it";
    }
    // Back in the own lane return_gap ahead of it: that much gained at the overtaking speed.
    const double to_complete_m = gain_m * kCruiseSpeed_m_s / overtake_m_s;
    if (wrong_way_m_ + to_complete_m > allowance_m) {
      return why + ": completing the pass would take " + about(to_complete_m) + " m more in lane " +
             pass_lane_ + " after " + about(wrong_way_m_) + " m, beyond the " + about(allowance_m) +
             " m a pass of its " + about(length_m) + " m may drive there; falling back behind it";
    }
    if (const auto goal = services().goal(); goal && to_complete_m > aheadOf(*goal)) {
      return why + ": the pass would end " + about(to_complete_m) + " m ahead, beyond the goal " +
             about(aheadOf(*goal)) + " m ahead; falling back behind it";
    }
    return std::nullopt;
  }

  /// Whether the car is ahead of a blockage that drives on: its far end behind the car.
  bool passedTheBlockageDrivingOn() const {
    if (!blockage_drives_off_) return false;
    const auto seen = services().laneBlockage(own_lane_, -kLookBehind_m, aheadOf(target_));
    return seen && seen->far_m < 0.0;
  }

  /// Falls back behind a blockage that drives off: stopped while it is beside or just ahead,
  /// then along a path to the own lane kFallBackGap_m behind its rear (planned again where
  /// the car ends it off the lane's centre); SUCCESS once the car is centred in its own lane.
  NodeStatus fallBack(const MotionState& state) {
    const auto lane = services().currentLane();
    if (lane && lane->id == own_lane_ &&
        std::abs(lane->offset_from_center_m) <= lane->in_lane_tolerance_m) {
      return NodeStatus::SUCCESS;
    }
    if (state.status != MotionStatus::running && state.status != MotionStatus::succeeded) {
      return statusOf(*this, state);
    }
    // A merge path is followed to its end: replanned to a goal that moves on, the lane change
    // would start afresh each second and never end.
    if (state.status == MotionStatus::running &&
        (fall_back_ == FallBack::merging ||
         (fall_back_ == FallBack::standing && services().now() < next_replan_s_))) {
      return NodeStatus::RUNNING;
    }
    next_replan_s_ = services().now() + kReplanPeriod_s;
    const auto blockage = services().laneBlockage(own_lane_, -kLookBehind_m, look_ahead_m_);
    const double merge_m = blockage ? blockage->near_m - kFallBackGap_m : kFallBackMinAhead_m;
    if (merge_m >= kFallBackMinAhead_m) {
      if (const auto merge = services().lanePoseAhead(own_lane_, merge_m)) {
        const PlanResult plan = services().plan(*merge, "");
        if (plan.ok()) {
          path_ = plan.path;
          setMotion(services().follow(path_, "FollowPath"));
          fall_back_ = FallBack::merging;
          return NodeStatus::RUNNING;
        }
      }
    }
    // Beside the blockage or just behind it: stopped, it drives on ahead.
    if (fall_back_ != FallBack::standing || state.status != MotionStatus::running) {
      setMotion(services().wait(std::max(wait_timeout_s_, kReplanPeriod_s)));
    }
    fall_back_ = FallBack::standing;
    return NodeStatus::RUNNING;
  }

  /// How far `pose` lies ahead of the car along its heading.
  double aheadOf(const Pose2D& pose) const {
    const Pose2D car = services().pose();
    return (geometry::position(pose) - geometry::position(car))
        .dot(geometry::headingVector(car.yaw));
  }

  std::string planFailure(const PlanResult& plan) const {
    return "cannot plan the pass to " + geometry::describe(aim()) + " under " +
           std::string(planning::toString(services().lanePolicy())) + ": " + plan.message;
  }

  /// Sets pass_side_ and looking_offset_m_ from where the pass lane lies beside the own
  /// one: the car looks from just inside the pass lane's edge (lanes of a road taken as
  /// equally wide), across any lane of our direction between them.
  void placePassLane() {
    const auto own = services().lanePoseAhead(own_lane_, 0.0);
    const auto other = services().lanePoseAhead(pass_lane_, 0.0);
    if (!own || !other) return;
    const Vec2 left = geometry::headingVector(own->yaw + 0.5 * geometry::kPi);
    const double across = (geometry::position(*other) - geometry::position(*own)).dot(left);
    pass_side_ = across > 0.0 ? 1.0 : -1.0;
    looking_offset_m_ =
        std::max(side_over_line_m_, std::abs(across) - 0.5 * own_lane_width_m_ - kPeekInsideEdge_m);
  }

  /// How far the car's reference point lies left of its own lane's centre (in whichever
  /// lane it is).
  double offsetFromOwnLane() const {
    const auto centre = services().lanePoseAhead(own_lane_, 0.0);
    if (!centre) return 0.0;
    const Vec2 left = geometry::headingVector(centre->yaw + 0.5 * geometry::kPi);
    return (geometry::position(services().pose()) - geometry::position(*centre)).dot(left);
  }

  double offsetTowardPass() const { return pass_side_ * offsetFromOwnLane(); }

  /// Whether the car, braking now, would stop at the pass lane's edge, where it looks past
  /// the blockage.
  bool atTheLaneEdge() const {
    const auto centre = services().lanePoseAhead(own_lane_, 0.0);
    if (!centre) return false;
    const double speed = services().velocity().speed_m_s;
    const double outward = pass_side_ * speed *
                           std::sin(geometry::normalizeAngle(services().pose().yaw - centre->yaw));
    const double drift = std::max(0.0, outward) * std::abs(speed) / (2.0 * kPeekBraking_m_s2);
    return offsetTowardPass() + drift >= looking_offset_m_;
  }

  /// Whether the car's front is beside the blockage within `margin_m`: from there on the
  /// pass goes on, as backing out would take longer than passing.
  bool besideTheBlockage(double margin_m = 0.0) const {
    return services()
        .laneBlockage(own_lane_, -kLookBehind_m, kBesideAhead_m + margin_m)
        .has_value();
  }

  /// Why the car must not go further out for lack of view, or nullopt. Short of the pass
  /// lane it goes where it likes; from the pass lane's edge on, it goes on while it sees enough of
  /// the pass lane to back out of what may come into view (kBackOutSeconds of traffic at
  /// unseen_speed), and beside the blockage only when it sees the pass lane free for the
  /// whole pass.
  std::optional<std::string> viewTooShortToGoOn() const {
    if (!atTheLaneEdge() || unseen_speed_m_s_ <= 0.0) return std::nullopt;
    const double ahead = aheadOf(target_);
    const double needed = ahead + unseen_speed_m_s_ * passSeconds(ahead);
    const double seen = services().laneSeenFree(pass_lane_, 0.0, needed).value_or(0.0);
    if (seen >= needed) return std::nullopt;
    // Stopped there, the car still counts as just before the blockage.
    const double speed = std::max(std::abs(services().velocity().speed_m_s), kLookingSpeed_m_s);
    const bool before_beside = besideTheBlockage(stoppingDistance(speed, kPeekBraking_m_s2, 0.0));
    if (!before_beside && seen >= unseen_speed_m_s_ * kBackOutSeconds) return std::nullopt;
    return "lane " + pass_lane_ + " is seen free only " + bt::convertToString(std::round(seen)) +
           " m ahead; the pass needs " + bt::convertToString(std::round(needed)) +
           " m, as far as traffic at " + bt::convertToString(unseen_speed_m_s_) +
           " m/s comes in the " + bt::convertToString(std::round(passSeconds(ahead))) +
           " s of the pass";
  }

  /// Seconds the pass is assumed to take over `ahead_m` to the return point, margin included.
  static double passSeconds(double ahead_m) { return ahead_m / kPassSpeed_m_s + kPassTimeMargin_s; }

  /// Backs the car into the centre of its own lane (its side is over the lane line while
  /// traffic comes), then waits there.
  NodeStatus startRetreat(const std::string& why) {
    const double offset = offsetFromOwnLane();
    Path back;
    const int steps = static_cast<int>(std::ceil(kRetreat_m / kRetreatPathSpacing_m));
    for (int i = 0; i <= steps; ++i) {
      const double behind = kRetreat_m * i / steps;
      const auto centre = services().lanePoseAhead(own_lane_, -behind);
      if (!centre) break;
      // A smoothstep from the car's offset to none: the path starts where the car is and
      // ends on the lane centre, heading along it.
      const double u = behind / kRetreat_m;
      const double remaining = offset * (1.0 - u * u * (3.0 - 2.0 * u));
      const Vec2 left = geometry::headingVector(centre->yaw + 0.5 * geometry::kPi);
      const Vec2 point = geometry::position(*centre) + remaining * left;
      back.poses.push_back({point.x(), point.y(), centre->yaw});
    }
    if (back.poses.size() < 2) return startWaiting(why);
    retreating_for_ = why;
    setMotion(services().follow(back, "FollowPath"));
    return NodeStatus::RUNNING;
  }

  /// Why the pass cannot start now (the pass lane is not clear or, from where the car looks
  /// past the blockage, not seen far enough; or no path; the car may wait for each to
  /// change), or nullopt with the pass's path from where the car is in path_.
  std::optional<std::string> whyNotPassing() {
    if (auto unclear = passLaneUnclear()) return unclear;
    if (auto unseen = viewTooShortToGoOn()) return unseen;
    const PlanResult plan = planPass();
    if (!plan.ok()) return planFailure(plan);
    path_ = plan.path;
    return std::nullopt;
  }

  /// Stops the car and waits, until the wait_timeout from the start.
  NodeStatus startWaiting(const std::string& why) {
    const double left_s = wait_deadline_s_ - services().now();
    if (left_s <= 0.0) return fail(*this, why);
    waiting_for_ = why;
    next_replan_s_ = services().now() + kReplanPeriod_s;
    setMotion(services().wait(left_s));
    return NodeStatus::RUNNING;
  }

  /// Where the pass drives now: beside the blockage's end (beside_shift_m_ further out than
  /// the pass lane's centre), then back to the own lane.
  Pose2D aim() const {
    if (returning_) return target_;
    const Vec2 out = pass_side_ * geometry::headingVector(beside_.yaw + 0.5 * geometry::kPi);
    const Vec2 at = geometry::position(beside_) + beside_shift_m_ * out;
    return {at.x(), at.y(), beside_.yaw};
  }

  /// Plans the pass to aim(). Where no path leads there beside the blockage, beside points
  /// from the pass lane's centre outward are tried, kBesideShiftStep_m apart, as far as the
  /// car's body stays in the pass lane (lanes of a road taken as equally wide): a blockage
  /// that reaches into the pass lane is passed round its perceived footprint through the
  /// free width beside it, not at the pass lane's centre.
  PlanResult planPass() {
    PlanResult plan = services().plan(aim(), "");
    if (plan.ok() || returning_) return plan;
    const double tried = beside_shift_m_;
    const double widest = 2.0 * side_over_line_m_;
    for (double shift = 0.0; shift <= widest + 1e-9; shift += kBesideShiftStep_m) {
      if (std::abs(shift - tried) < 1e-9) continue;
      beside_shift_m_ = shift;
      PlanResult shifted = services().plan(aim(), "");
      if (shifted.ok()) return shifted;
    }
    beside_shift_m_ = tried;
    return plan;
  }

  /// Moves the pose beside the blockage's end and the return point further when more of
  /// the blockage has come into view; the car aims beside it again if it had turned back.
  void updateTarget() {
    const auto blockage = blockageAhead(-kLookBehind_m, aheadOf(target_));
    if (!blockage) return;
    if (besideAhead(*blockage) > aheadOf(beside_) + kTargetUpdate_m) {
      if (const auto moved = services().lanePoseAhead(pass_lane_, besideAhead(*blockage))) {
        beside_ = *moved;
        target_moved_ = true;
        if (aheadOf(beside_) > kHandover_m) returning_ = false;
      }
    }
    const double wanted = returnAhead(*blockage);
    if (wanted <= aheadOf(target_) + kTargetUpdate_m) return;
    if (const auto moved = services().lanePoseAhead(own_lane_, wanted)) {
      target_ = *moved;
      target_moved_ = true;
    }
  }

  /// Why the pass lane is not clear from the car to the return point, or nullopt when it
  /// is. Returns beside the blockage of the own lane are the blockage itself (a vehicle
  /// standing over the lane line), not traffic.
  std::optional<std::string> passLaneUnclear() const {
    const double ahead = aheadOf(target_);
    std::vector<std::pair<double, double>> stretches;
    const auto own = services().laneBlockage(own_lane_, -kLookBehind_m, ahead);
    if (own) {
      stretches = {{0.0, own->near_m - kBlockageMargin_m},
                   {blockageAhead(own->near_m, own->near_m)->far_m + kBlockageMargin_m, ahead}};
    } else {
      stretches = {{0.0, ahead}};
    }
    for (const auto& [from, to] : stretches) {
      if (from >= to) continue;
      if (const auto seen = services().laneBlockage(pass_lane_, from, to)) {
        return "lane " + pass_lane_ + " is not clear: something " +
               bt::convertToString(std::round(seen->near_m)) + " m ahead, within the " +
               bt::convertToString(std::round(ahead)) + " m of the pass";
      }
    }
    return trafficReachingThePass(ahead);
  }

  /// A track in the pass lane that comes toward the car and reaches the stretch of the pass
  /// before the pass is done, or nullopt.
  std::optional<std::string> trafficReachingThePass(double ahead) const {
    const double pass_s = passSeconds(ahead);
    const Vec2 heading = geometry::headingVector(services().pose().yaw);
    for (const perception::Track& track : services().tracks()) {
      if (track.lane != pass_lane_) continue;
      const double closing = -track.velocity.dot(heading);
      if (closing < kClosingSpeed_m_s) continue;
      const double front =
          aheadOf({track.position.x(), track.position.y(), 0.0}) - 0.5 * track.length_m;
      if (front < 0.0) continue;
      const double arrival_s = std::max(0.0, front - ahead) / closing;
      if (arrival_s >= pass_s) continue;
      return "lane " + pass_lane_ + " is not clear: track " + std::to_string(track.id) + " " +
             bt::convertToString(std::round(front)) + " m ahead comes toward the car at " +
             bt::convertToString(std::round(closing * 10.0) / 10.0) + " m/s and reaches the " +
             bt::convertToString(std::round(ahead)) + " m of the pass in " +
             bt::convertToString(std::round(arrival_s * 10.0) / 10.0) + " s, within the " +
             bt::convertToString(std::round(pass_s)) + " s the pass needs";
    }
    return std::nullopt;
  }

  std::string own_lane_;
  std::string pass_lane_;
  double return_gap_m_ = 0.0;
  double assumed_length_m_ = 0.0;
  double wait_timeout_s_ = 0.0;
  double wait_deadline_s_ = 0.0;
  double unseen_speed_m_s_ = 0.0;
  /// +1 when the pass lane lies left of the own lane, -1 right.
  double pass_side_ = 1.0;
  /// How far toward the pass lane the car looks past the blockage from.
  double looking_offset_m_ = 0.0;
  Pose2D target_;
  Pose2D beside_;
  bool returning_ = false;
  bool left_own_lane_ = false;
  /// Set once the car is beside the blockage; it no longer turns back.
  bool committed_ = false;
  double own_lane_width_m_ = 0.0;
  /// sideOverLineOffset of the own lane: further toward the pass lane the car's side may be
  /// over the lane line.
  double side_over_line_m_ = 0.0;
  /// How far beyond the pass lane's centre, away from the own lane, the pass aims beside the
  /// blockage.
  double beside_shift_m_ = 0.0;
  bool target_moved_ = false;
  /// Set while the car waits in its own lane: why it does.
  std::optional<std::string> waiting_for_;
  /// Set while the car backs into its own lane: why it does.
  std::optional<std::string> retreating_for_;
  /// Set while the car falls back behind a blockage that drives off: why it does.
  std::optional<std::string> falling_back_for_;
  /// What the car does while it falls back: it stands while the blockage is beside or just
  /// ahead, then follows a merge path behind it.
  enum class FallBack { starting, standing, merging };
  FallBack fall_back_ = FallBack::starting;
  /// Where the first return of the blockage was while its track drove off, the oldest first.
  struct RearSample {
    double time_s = 0.0;
    Vec2 position;
  };
  std::deque<RearSample> rear_samples_;
  bool blockage_drives_off_ = false;
  /// Metres driven in lanes of the other direction since the pass began.
  double wrong_way_m_ = 0.0;
  Pose2D last_pose_;
  double look_ahead_m_ = 0.0;
  Path path_;
  double next_replan_s_ = 0.0;
};

}  // namespace

void registerPassObstacle(bt::BehaviorTreeFactory& factory, const ServicesPtr& services) {
  factory.registerNodeType<PassObstacle>(
      "PassObstacle",
      "Passes what blocks the car's lane through lane (planned, replanned each second as more "
      "of it is seen) and returns to the own lane return_gap beyond it; first waits, stopped in "
      "its lane, at most wait_timeout for the pass lane to clear.",
      services);
}

}  // namespace p2p::nav::leaves
