#include "prompts_to_pavement/agents/bt_validator.hpp"

namespace p2p::agents {

TreeValidator makeBtValidator(const bt::BehaviorTreeFactory& factory,
                              bt::ValidatorOptions options) {
  return [&factory, options = std::move(options)](const std::string& xml) {
    std::vector<ValidationProblem> problems;
    for (const auto& problem : bt::validate(factory, xml, options)) {
      problems.push_back(ValidationProblem{problem.line, problem.node_path, problem.message});
    }
    return problems;
  };
}

}  // namespace p2p::agents
