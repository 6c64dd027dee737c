#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "prompts_to_pavement/agents/agents.hpp"
#include "prompts_to_pavement/agents/catalog_text.hpp"
#include "prompts_to_pavement/agents/chat_client.hpp"
#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/agents/prompts.hpp"
#include "prompts_to_pavement/agents/report.hpp"
#include "prompts_to_pavement/agents/subtree.hpp"

namespace p2p::agents {

/// What the pipeline looks at: the front-camera frame when the tree failed, the failure report
/// (BtFailure as JSON) and an optional operator instruction for the Planner.
struct PipelineInput {
  cv::Mat frame_bgr;
  nlohmann::json failure_context = nlohmann::json::object();
  std::string operator_instruction;
};

/// The outcome: a validated AgentPatch document (kPatched only), or why there is none.
struct PipelineResult {
  PipelineOutcome outcome = PipelineOutcome::kFailSafe;
  std::string xml;  ///< empty unless kPatched; always passed the validator
  std::string reason;
  RunReport report;
};

/// Descriptor -> Planner (skipped when the scene is not critical and no operator
/// instruction was given) -> Generator (one request per sub-goal, each answer validated and
/// re-asked with the validator's messages up to max_reasks times) -> joined AgentPatch tree,
/// validated once more. Never returns an unvalidated tree. Thread-safe for concurrent run()s.
class Pipeline {
 public:
  /// `catalog_xml` is the `<TreeNodesModel>` the Generator may use (trees/catalog.xml).
  static Result<Pipeline> create(const AgentsConfig& config, PromptLibrary prompts,
                                 const std::string& catalog_xml, TreeValidator validator,
                                 std::shared_ptr<const ChatClient> client = nullptr);

  PipelineResult run(const PipelineInput& input) const;

  /// The catalog as the Generator sees it for one sub-goal.
  std::string catalogTextFor(const std::string& subgoal) const;
  const ChatClient& client() const { return *client_; }

 private:
  Pipeline() = default;

  /// Sends one request and records it in the report (latency, tokens, output or error).
  Result<ChatResponse> call(const std::string& agent, const ChatRequest& request, int subgoal_index,
                            int attempt, RunReport& report) const;
  /// The validated root element for one sub-goal, or the reason it could not be produced.
  Result<std::string> generateSubtree(const std::string& subgoal, int index,
                                      RunReport& report) const;

  AgentsConfig config_;
  PromptLibrary prompts_;
  std::vector<CatalogNode> catalog_;
  TreeValidator validator_;
  std::shared_ptr<const ChatClient> client_;
};

}  // namespace p2p::agents
