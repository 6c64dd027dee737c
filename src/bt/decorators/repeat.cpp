#include "prompts_to_pavement/bt/decorators/repeat.hpp"

namespace p2p::bt {

PortsList Repeat::providedPorts() {
  return {InputPort<int>("num_cycles", "Successful cycles before succeeding; -1 repeats forever")
              .range(-1, 10000)};
}

NodeStatus Repeat::tick() {
  return tickRepeating(getInput<int>("num_cycles").valueOr(1));
}

}  // namespace p2p::bt
