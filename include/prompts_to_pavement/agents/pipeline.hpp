#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "prompts_to_pavement/agents/agents.hpp"
#include "prompts_to_pavement/agents/catalog_text.hpp"
#include "prompts_to_pavement/agents/chat_client.hpp"
#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/agents/error.hpp"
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
  /// Patches of similar earlier failures (the library's nearest entries that did not verify
  /// here), nearest first: the Generator's examples (buildGeneratorRequest bounds them).
  std::vector<std::string> patch_examples;
};

/// The outcome: a validated AgentPatch document (kPatched only), or why there is none.
struct PipelineResult {
  PipelineOutcome outcome = PipelineOutcome::kFailSafe;
  std::string xml;  ///< empty unless kPatched; always passed the validator
  std::string reason;
  /// The error that ended a kFailSafe run (kInvalidTree for a joined tree the validator
  /// refuses); unset otherwise.
  std::optional<ErrorKind> error_kind;
  RunReport report;
};

/// Descriptor -> Planner (skipped when the scene is not critical and no operator
/// instruction was given) -> Generator (one request per sub-goal, up to
/// generator_concurrency at once) -> joined AgentPatch tree, validated once more. Every
/// answer is read leniently and checked (schema, bounds, and for the Generator the XML
/// guards, v3 -> v4 and letter-case repairs, and the validator); an answer that still has
/// problems is re-asked with them while the run's shared re-ask budget lasts. The whole run
/// ends at the deadline. Never returns an unvalidated tree. Thread-safe for concurrent run()s.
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

  struct Run;  ///< one run()'s deadline and shared re-ask budget
  /// Checks one answer's text; the value it accepts is what ask() returns.
  using Interpret = std::function<CheckedAnswer(const std::string& raw_content)>;

  /// Sends one request and records it in the report (latency, tokens, output or error).
  Result<ChatResponse> call(const std::string& agent, const ChatRequest& request, int subgoal_index,
                            int attempt, Run& run, RunReport& report) const;
  /// One agent's exchange: asks, checks the answer with `interpret`, and re-asks with its
  /// problems while the shared budget lasts. `label` prefixes the report's messages.
  Result<nlohmann::json> ask(const std::string& agent, const std::string& label,
                             const AgentPrompt& prompt, ChatRequest request, int subgoal_index,
                             const Interpret& interpret, Run& run, RunReport& report) const;
  /// The checked Generator answer for one sub-goal: its validated root element.
  CheckedAnswer checkSubtree(const std::string& raw_content, int index) const;
  /// The validated root elements of all sub-goals, in plan order.
  Result<std::vector<std::string>> generateAll(const std::vector<std::string>& subgoals,
                                               const std::vector<std::string>& patch_examples,
                                               Run& run, RunReport& report) const;

  AgentsConfig config_;
  PromptLibrary prompts_;
  std::vector<CatalogNode> catalog_;
  TreeValidator validator_;
  std::shared_ptr<const ChatClient> client_;
};

}  // namespace p2p::agents
