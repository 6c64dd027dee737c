#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/agents/answer_check.hpp"
#include "prompts_to_pavement/agents/chat_client.hpp"
#include "prompts_to_pavement/agents/prompts.hpp"

namespace p2p::agents {

/// A symbol of the Descriptor's chain of symbols: one object in the frame.
struct SceneObject {
  std::string symbol;
  std::string type;
  std::string lane;
  double distance_m = 0;
  double lateral_m = 0;  ///< left positive
  std::string description;
};

/// The Descriptor's answer.
struct SceneReport {
  std::vector<SceneObject> objects;
  nlohmann::json relations;  ///< [{expression, meaning}]
  std::string verification;
  int confidence = 0;  ///< 0-100
  bool isCritical = false;
  std::string issueExplanation;
  std::string sceneDescription;
};

/// The Planner's answer: ordered plain-English sub-goals, each of which must succeed.
struct Plan {
  std::string reasoning;
  std::vector<std::string> subgoals;
};

/// Descriptor request: system prompt, few-shots, then the failure report and the frame.
Result<ChatRequest> buildDescriptorRequest(const AgentPrompt& prompt, const std::string& model,
                                           const AgentSettings& settings, const ImagePart& frame,
                                           const nlohmann::json& failure_context);
/// A Descriptor answer that passed checkJsonAnswer against the Descriptor schema.
Result<SceneReport> parseSceneReport(const nlohmann::json& content);

/// Planner request; an empty operator instruction is shown as "none".
Result<ChatRequest> buildPlannerRequest(const AgentPrompt& prompt, const std::string& model,
                                        const AgentSettings& settings, const nlohmann::json& scene,
                                        const nlohmann::json& failure_context,
                                        const std::string& operator_instruction);
/// A Planner answer that passed checkJsonAnswer; a plan needs 1..max_subgoals non-empty steps.
Result<Plan> parsePlan(const nlohmann::json& content, int max_subgoals);

/// The most earlier patches one Generator request shows, and the most bytes of each (a
/// larger one is left out): the examples add at most 3 x 2 KiB (about 1,500 tokens).
constexpr std::size_t kMaxPatchExamples = 3;
constexpr std::size_t kMaxPatchExampleBytes = 2048;

/// Generator request for one sub-goal; `catalog_text` is renderCatalogText's output.
/// `patch_examples` (patch XML, nearest first) go in the prompt's library section before
/// the sub-goal, within the bounds above; none: the request is the same as without them.
Result<ChatRequest> buildGeneratorRequest(const AgentPrompt& prompt, const std::string& model,
                                          const AgentSettings& settings,
                                          const std::string& catalog_text,
                                          const std::string& subgoal,
                                          const std::vector<std::string>& patch_examples = {});
/// Continues an agent's conversation after a rejected answer: the answer as the assistant
/// turn, then the problems (one per line) in the prompt's repair section as the next user turn.
Result<ChatRequest> appendRepairTurn(const AgentPrompt& prompt, ChatRequest request,
                                     const std::string& rejected_answer,
                                     const std::vector<std::string>& problems);
/// The subtree XML of a Generator answer as the model wrote it: the `xml` field of the JSON
/// answer, or the answer itself when it is XML (fenced or not) instead of the JSON wrapper.
CheckedAnswer checkGeneratorAnswer(const std::string& text, const nlohmann::json& schema);

}  // namespace p2p::agents
