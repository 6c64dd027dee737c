#include "prompts_to_pavement/agents/pipeline.hpp"

#include <chrono>

#include "prompts_to_pavement/agents/catalog_text.hpp"
#include "prompts_to_pavement/agents/image.hpp"
#include "prompts_to_pavement/agents/tokens.hpp"

namespace p2p::agents {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

PipelineResult finish(RunReport report, PipelineOutcome outcome, std::string reason,
                      Clock::time_point start, std::string xml = "") {
  report.outcome = outcome;
  report.reason = reason;
  report.final_xml = xml;
  report.total_ms = millisecondsSince(start);
  PipelineResult result;
  result.outcome = outcome;
  result.xml = std::move(xml);
  result.reason = std::move(reason);
  result.report = std::move(report);
  return result;
}

}  // namespace

Result<Pipeline> Pipeline::create(const AgentsConfig& config, PromptLibrary prompts,
                                  const std::string& catalog_xml, TreeValidator validator,
                                  std::shared_ptr<const ChatClient> client) {
  auto catalog = parseCatalogXml(catalog_xml);
  if (!catalog.ok()) return catalog.error();
  if (catalog->empty()) return Error{ErrorKind::kConfig, "catalog declares no nodes"};
  if (!validator) return Error{ErrorKind::kConfig, "pipeline needs a tree validator"};
  Pipeline pipeline;
  pipeline.config_ = config;
  pipeline.prompts_ = std::move(prompts);
  pipeline.catalog_ = std::move(catalog).value();
  pipeline.validator_ = std::move(validator);
  pipeline.client_ = client ? std::move(client) : std::make_shared<ChatClient>(config.endpoint);
  return pipeline;
}

std::string Pipeline::catalogTextFor(const std::string& subgoal) const {
  return renderCatalogText(catalog_, subgoal);
}

Result<ChatResponse> Pipeline::call(const std::string& agent, const ChatRequest& request,
                                    int subgoal_index, int attempt, RunReport& report) const {
  AgentCall record;
  record.agent = agent;
  record.subgoal_index = subgoal_index;
  record.attempt = attempt;
  const auto start = Clock::now();
  auto response = client_->complete(request);
  record.latency_ms = millisecondsSince(start);
  if (response.ok() && response->usage) {
    record.prompt_tokens = response->usage->prompt_tokens;
    record.completion_tokens = response->usage->completion_tokens;
  } else {
    record.tokens_estimated = true;
    record.prompt_tokens = estimatePromptTokens(request);
    record.completion_tokens = response.ok() ? estimateTextTokens(response->raw_content) : 0;
  }
  if (response.ok()) {
    record.http_attempts = response->attempts;
    record.output = response->content;
  } else {
    record.http_attempts = response.error().attempts;
    record.error = response.error().describe();
  }
  report.calls.push_back(std::move(record));
  return response;
}

Result<std::string> Pipeline::generateSubtree(const std::string& subgoal, int index,
                                              RunReport& report) const {
  const std::string label = "sub-goal " + std::to_string(index + 1);
  auto request = buildGeneratorRequest(prompts_.generator, config_.modelFor(config_.generator),
                                       config_.generator, catalogTextFor(subgoal), subgoal);
  if (!request.ok()) return request.error();
  std::vector<std::string> messages;
  std::string rejected_answer;
  for (int attempt = 0; attempt <= config_.pipeline.max_reasks; ++attempt) {
    if (attempt > 0) {
      auto repaired =
          appendRepairTurn(prompts_.generator, request.value(), rejected_answer, messages);
      if (!repaired.ok()) return repaired.error();
      request = std::move(repaired);
    }
    auto response = call("generator", request.value(), index, attempt, report);
    if (!response.ok()) return response.error();
    rejected_answer = response->raw_content;
    std::vector<ValidationProblem> problems;
    auto xml = parseGeneratedXml(response->content);
    if (!xml.ok()) {
      problems.push_back(ValidationProblem{0, "", xml.error().message});
    } else if (auto root = extractSubtreeRoot(xml.value(), problems); root.ok()) {
      problems = validator_(
          wrapTree(std::string(kAgentPatchTreeId) + "_" + std::to_string(index + 1), root.value()));
      if (problems.empty()) return root.value();
    }
    messages.clear();
    for (const auto& problem : problems) {
      messages.push_back(problem.describe());
      report.validator_messages.push_back(label + " (answer " + std::to_string(attempt + 1) +
                                          "): " + problem.describe());
    }
  }
  std::string last;
  for (const auto& message : messages) last += (last.empty() ? "" : "; ") + message;
  return Error{ErrorKind::kInvalidTree, label + " '" + subgoal + "' still fails validation after " +
                                            std::to_string(config_.pipeline.max_reasks) +
                                            " re-asks: " + last};
}

PipelineResult Pipeline::run(const PipelineInput& input) const {
  const auto start = Clock::now();
  RunReport report;
  auto fail = [&](const std::string& reason) {
    return finish(std::move(report), PipelineOutcome::kFailSafe, reason, start);
  };

  auto frame = encodeJpegPart(input.frame_bgr, config_.descriptor.image_width,
                              config_.descriptor.image_detail);
  if (!frame.ok()) return fail("Descriptor input: " + frame.error().message);
  auto descriptor_request =
      buildDescriptorRequest(prompts_.descriptor, config_.modelFor(config_.descriptor),
                             config_.descriptor, frame.value(), input.failure_context);
  if (!descriptor_request.ok()) return fail(descriptor_request.error().message);
  auto described = call("descriptor", descriptor_request.value(), -1, 0, report);
  if (!described.ok()) return fail("Descriptor failed: " + described.error().describe());
  auto scene = parseSceneReport(described->content);
  if (!scene.ok()) return fail(scene.error().message);
  report.scene = described->content;
  // An operator's instruction is acted on whatever the Descriptor judged: the operator asked.
  if (!scene->isCritical && input.operator_instruction.empty()) {
    return finish(std::move(report), PipelineOutcome::kNotCritical,
                  "Descriptor: not critical (confidence " + std::to_string(scene->confidence) +
                      "): " + scene->issueExplanation,
                  start);
  }

  auto planner_request =
      buildPlannerRequest(prompts_.planner, config_.modelFor(config_.planner), config_.planner,
                          described->content, input.failure_context, input.operator_instruction);
  if (!planner_request.ok()) return fail(planner_request.error().message);
  auto planned = call("planner", planner_request.value(), -1, 0, report);
  if (!planned.ok()) return fail("Planner failed: " + planned.error().describe());
  auto plan = parsePlan(planned->content);
  if (!plan.ok()) return fail(plan.error().message);
  report.plan = planned->content;

  std::vector<std::string> roots;
  for (size_t i = 0; i < plan->subgoals.size(); ++i) {
    auto root = generateSubtree(plan->subgoals[i], static_cast<int>(i), report);
    if (!root.ok()) return fail("Generator: " + root.error().message);
    roots.push_back(std::move(root).value());
  }

  const std::string joined = joinSubtrees(roots);
  const auto problems = validator_(joined);
  if (!problems.empty()) {
    std::string reason = "joined AgentPatch tree fails validation:";
    for (const auto& problem : problems) {
      report.validator_messages.push_back("AgentPatch: " + problem.describe());
      reason += " " + problem.describe() + ";";
    }
    reason.pop_back();
    return fail(reason);
  }
  return finish(std::move(report), PipelineOutcome::kPatched, "", start, joined);
}

}  // namespace p2p::agents
