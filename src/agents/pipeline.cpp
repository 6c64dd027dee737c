#include "prompts_to_pavement/agents/pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <optional>
#include <thread>

#include "prompts_to_pavement/agents/catalog_text.hpp"
#include "prompts_to_pavement/agents/image.hpp"
#include "prompts_to_pavement/agents/tokens.hpp"

namespace p2p::agents {
namespace {

using Clock = std::chrono::steady_clock;

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += (text.empty() ? "" : "; ") + line;
  return text;
}

std::string capitalized(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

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

struct Pipeline::Run {
  Clock::time_point deadline;
  std::atomic<int> reasks_left{0};
  std::atomic<bool> failed{false};  ///< a sub-goal failed: start no further Generator requests

  /// Takes one re-ask from the shared budget; false when it is spent.
  bool takeReask() { return reasks_left.fetch_sub(1) > 0; }
};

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
  // The configured bound is the one the model is told and the one the check enforces.
  auto& subgoals = pipeline.prompts_.planner.schema["properties"]["subgoals"];
  subgoals["minItems"] = 1;
  subgoals["maxItems"] = config.pipeline.max_subgoals;
  pipeline.catalog_ = std::move(catalog).value();
  pipeline.validator_ = std::move(validator);
  pipeline.client_ = client ? std::move(client) : std::make_shared<ChatClient>(config.endpoint);
  return pipeline;
}

std::string Pipeline::catalogTextFor(const std::string& subgoal) const {
  return renderCatalogText(catalog_, subgoal);
}

Result<ChatResponse> Pipeline::call(const std::string& agent, const ChatRequest& request,
                                    int subgoal_index, int attempt, Run& run,
                                    RunReport& report) const {
  AgentCall record;
  record.agent = agent;
  record.subgoal_index = subgoal_index;
  record.attempt = attempt;
  const auto start = Clock::now();
  auto response = client_->complete(request, run.deadline);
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
    record.output =
        response->content.is_null() ? nlohmann::json(response->raw_content) : response->content;
  } else {
    record.http_attempts = response.error().attempts;
    record.error = response.error().describe();
  }
  report.calls.push_back(std::move(record));
  return response;
}

Result<nlohmann::json> Pipeline::ask(const std::string& agent, const std::string& label,
                                     const AgentPrompt& prompt, ChatRequest request,
                                     int subgoal_index, const Interpret& interpret, Run& run,
                                     RunReport& report) const {
  for (int attempt = 0;; ++attempt) {
    auto response = call(agent, request, subgoal_index, attempt, run, report);
    if (!response.ok()) return response.error();
    const std::string answer_label = label + " (answer " + std::to_string(attempt + 1) + "): ";
    CheckedAnswer checked = interpret(response->raw_content);
    for (const auto& correction : checked.corrections) {
      report.corrections.push_back(answer_label + correction);
    }
    if (checked.ok()) return std::move(checked.value);
    for (const auto& problem : checked.problems) {
      report.validator_messages.push_back(answer_label + problem);
    }
    if (!run.takeReask()) {
      return Error{ErrorKind::kInvalidAnswer,
                   label + " answer still has problems after " + std::to_string(attempt) +
                       " re-asks (the budget of " + std::to_string(config_.pipeline.max_reasks) +
                       " is shared by all agents and spent): " + joined(checked.problems)};
    }
    auto repaired =
        appendRepairTurn(prompt, std::move(request), response->raw_content, checked.problems);
    if (!repaired.ok()) return repaired.error();
    request = std::move(repaired).value();
  }
}

CheckedAnswer Pipeline::checkSubtree(const std::string& raw_content, int index) const {
  CheckedAnswer answer = checkGeneratorAnswer(raw_content, prompts_.generator.schema);
  if (!answer.ok()) return answer;
  const std::string original = answer.value.get<std::string>();
  const auto& settings = config_.pipeline;
  const SubtreeLimits limits{settings.max_subtree_bytes, settings.max_subtree_depth,
                             settings.max_subtree_nodes};
  auto problems = guardGeneratedXml(original, limits);
  if (problems.empty()) {
    const std::string repaired = repairGeneratedXml(original, catalog_, answer.corrections);
    if (auto root = extractSubtreeRoot(repaired, problems); root.ok()) {
      problems = validator_(
          wrapTree(std::string(kAgentPatchTreeId) + "_" + std::to_string(index + 1), root.value()));
      if (problems.empty()) answer.value = root.value();
    }
  }
  for (const auto& problem : problems) answer.problems.push_back(problem.describe());
  return answer;
}

Result<std::vector<std::string>> Pipeline::generateAll(
    const std::vector<std::string>& subgoals, const std::vector<std::string>& patch_examples,
    Run& run, RunReport& report) const {
  const size_t count = subgoals.size();
  std::vector<std::optional<Result<std::string>>> roots(count);
  std::vector<RunReport> parts(count);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t index = next++; index < count; index = next++) {
      // Later sub-goals are not worth their tokens once an earlier-taken one has failed.
      if (run.failed) continue;
      const std::string label = "sub-goal " + std::to_string(index + 1);
      auto request = buildGeneratorRequest(prompts_.generator, config_.modelFor(config_.generator),
                                           config_.generator, catalogTextFor(subgoals[index]),
                                           subgoals[index], patch_examples);
      if (!request.ok()) {
        roots[index] = request.error();
      } else {
        const int subgoal_index = static_cast<int>(index);
        auto root = ask(
            "generator", label, prompts_.generator, std::move(request).value(), subgoal_index,
            [&](const std::string& raw) { return checkSubtree(raw, subgoal_index); }, run,
            parts[index]);
        if (root.ok()) {
          roots[index] = root->get<std::string>();
        } else {
          Error error = root.error();
          error.message = label + " '" + subgoals[index] + "': " + error.message;
          roots[index] = std::move(error);
        }
      }
      if (!roots[index]->ok()) run.failed = true;
    }
  };
  const size_t threads =
      std::min(count, static_cast<size_t>(std::max(1, config_.pipeline.generator_concurrency)));
  std::vector<std::thread> helpers;
  for (size_t i = 1; i < threads; ++i) helpers.emplace_back(work);
  work();
  for (auto& helper : helpers) helper.join();

  std::vector<std::string> joined_roots;
  std::optional<Error> first_error;
  for (size_t index = 0; index < count; ++index) {
    report.append(std::move(parts[index]));
    if (first_error || !roots[index]) continue;
    if (!roots[index]->ok()) {
      first_error = roots[index]->error();
    } else {
      joined_roots.push_back(std::move(*roots[index]).value());
    }
  }
  if (first_error) return *first_error;
  return joined_roots;
}

PipelineResult Pipeline::run(const PipelineInput& input) const {
  const auto start = Clock::now();
  Run run;
  run.deadline = start + std::chrono::milliseconds(config_.pipeline.deadline_ms);
  run.reasks_left = config_.pipeline.max_reasks;
  RunReport report;
  report.failure_context = input.failure_context;
  auto fail = [&](const std::string& agent, const Error& error) {
    std::string reason = capitalized(agent) + " failed: " + error.describe();
    if (error.kind == ErrorKind::kDeadline) {
      reason = "deadline of " + std::to_string(config_.pipeline.deadline_ms) +
               " ms passed in the " + capitalized(agent) + ": " + error.message;
    }
    PipelineResult result = finish(std::move(report), PipelineOutcome::kFailSafe, reason, start);
    result.error_kind = error.kind;
    return result;
  };
  auto checkJson = [](const nlohmann::json& schema) {
    return [&schema](const std::string& raw) { return checkJsonAnswer(raw, schema); };
  };

  auto frame = encodeJpegPart(input.frame_bgr, config_.descriptor.image_width,
                              config_.descriptor.image_detail);
  if (!frame.ok()) return fail("descriptor", frame.error());
  auto descriptor_request =
      buildDescriptorRequest(prompts_.descriptor, config_.modelFor(config_.descriptor),
                             config_.descriptor, frame.value(), input.failure_context);
  if (!descriptor_request.ok()) return fail("descriptor", descriptor_request.error());
  auto scene_json =
      ask("descriptor", "descriptor", prompts_.descriptor, std::move(descriptor_request).value(),
          -1, checkJson(prompts_.descriptor.schema), run, report);
  if (!scene_json.ok()) return fail("descriptor", scene_json.error());
  auto scene = parseSceneReport(scene_json.value());
  if (!scene.ok()) return fail("descriptor", scene.error());
  report.scene = scene_json.value();
  // An operator's instruction is acted on whatever the Descriptor judged: the operator asked.
  if (!scene->isCritical && input.operator_instruction.empty()) {
    return finish(std::move(report), PipelineOutcome::kNotCritical,
                  "Descriptor: not critical (confidence " + std::to_string(scene->confidence) +
                      "): " + scene->issueExplanation,
                  start);
  }

  // The Planner sees the checked and corrected scene, not the Descriptor's raw text.
  auto planner_request =
      buildPlannerRequest(prompts_.planner, config_.modelFor(config_.planner), config_.planner,
                          report.scene, input.failure_context, input.operator_instruction);
  if (!planner_request.ok()) return fail("planner", planner_request.error());
  const int max_subgoals = config_.pipeline.max_subgoals;
  auto plan_json = ask(
      "planner", "planner", prompts_.planner, std::move(planner_request).value(), -1,
      [&](const std::string& raw) {
        CheckedAnswer answer = checkJsonAnswer(raw, prompts_.planner.schema);
        if (answer.ok()) {
          auto plan = parsePlan(answer.value, max_subgoals);
          if (!plan.ok()) answer.problems.push_back(plan.error().message);
        }
        return answer;
      },
      run, report);
  if (!plan_json.ok()) return fail("planner", plan_json.error());
  auto plan = parsePlan(plan_json.value(), max_subgoals);
  if (!plan.ok()) return fail("planner", plan.error());
  report.plan = plan_json.value();

  auto roots = generateAll(plan->subgoals, input.patch_examples, run, report);
  if (!roots.ok()) return fail("generator", roots.error());

  const std::string joined_xml = joinSubtrees(roots.value());
  const auto problems = validator_(joined_xml);
  if (!problems.empty()) {
    std::string reason = "joined AgentPatch tree fails validation:";
    for (const auto& problem : problems) {
      report.validator_messages.push_back("AgentPatch: " + problem.describe());
      reason += " " + problem.describe() + ";";
    }
    reason.pop_back();
    PipelineResult result = finish(std::move(report), PipelineOutcome::kFailSafe, reason, start);
    result.error_kind = ErrorKind::kInvalidTree;
    return result;
  }
  return finish(std::move(report), PipelineOutcome::kPatched, "", start, joined_xml);
}

}  // namespace p2p::agents
