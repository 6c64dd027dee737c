#pragma once

#include <chrono>

namespace p2p::bt {

/// Time since an arbitrary epoch; only differences are meaningful.
using Duration = std::chrono::nanoseconds;

/// The time source of Timeout, Delay, RateController, Sleep and the loggers. Inject a
/// FakeClock in tests, or a simulation clock, through `BehaviorTreeFactory::setClock`.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual Duration now() const = 0;
};

/// std::chrono::steady_clock.
class SteadyClock : public Clock {
 public:
  Duration now() const override {
    return std::chrono::duration_cast<Duration>(
        std::chrono::steady_clock::now().time_since_epoch());
  }
};

/// A clock that moves only when told to.
class FakeClock : public Clock {
 public:
  Duration now() const override { return now_; }
  void advance(Duration step) { now_ += step; }
  void set(Duration time) { now_ = time; }

 private:
  Duration now_{0};
};

}  // namespace p2p::bt
