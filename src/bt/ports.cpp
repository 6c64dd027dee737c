#include "prompts_to_pavement/bt/ports.hpp"

namespace p2p::bt {

std::string_view toString(PortDirection direction) {
  switch (direction) {
    case PortDirection::INPUT:
      return "input_port";
    case PortDirection::OUTPUT:
      return "output_port";
    case PortDirection::INOUT:
      return "inout_port";
  }
  return "port";
}

bool isBlackboardReference(std::string_view text, std::string_view* key) {
  if (text.size() < 3 || text.front() != '{' || text.back() != '}') return false;
  if (key != nullptr) *key = text.substr(1, text.size() - 2);
  return true;
}

}  // namespace p2p::bt
