#pragma once

#include <chrono>

#include "prompts_to_pavement/bt/clock.hpp"
#include "prompts_to_pavement/nav/services.hpp"

namespace p2p::nav {

/// The tree's clock read from the services (sim time in process, ROS time over ROS), so
/// RateController, Timeout and Delay follow the car's time rather than the wall clock.
class ServicesClock : public bt::Clock {
 public:
  explicit ServicesClock(const Services& services) : services_(services) {}
  bt::Duration now() const override {
    return std::chrono::duration_cast<bt::Duration>(std::chrono::duration<double>(services_.now()));
  }

 private:
  const Services& services_;
};

}  // namespace p2p::nav
