#include "prompts_to_pavement/bt/decorators/retry.hpp"

namespace p2p::bt {

PortsList RetryUntilSuccessful::providedPorts() {
  return {InputPort<int>("num_attempts", "Attempts before failing; -1 retries forever")
              .range(-1, 10000)};
}

NodeStatus RetryUntilSuccessful::tick() {
  return tickRepeating(getInput<int>("num_attempts").valueOr(1));
}

}  // namespace p2p::bt
