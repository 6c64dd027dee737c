#include "prompts_to_pavement/repair/repair_loop.hpp"

#include <iomanip>
#include <sstream>
#include <utility>

namespace p2p::repair {
namespace {

std::string formatMs(double ms) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << ms << " ms";
  return out.str();
}

}  // namespace

const char* toString(OperatorCause cause) {
  switch (cause) {
    case OperatorCause::planned:
      return "planned";
    case OperatorCause::no_verified_patch:
      return "no_verified_patch";
    case OperatorCause::not_critical:
      return "not_critical";
    case OperatorCause::endpoint:
      return "endpoint";
    case OperatorCause::invalid_answer:
      return "invalid_answer";
    case OperatorCause::deadline:
      return "deadline";
    case OperatorCause::budget:
      return "budget";
    case OperatorCause::no_perception:
      return "no_perception";
  }
  return "unknown";
}

bool isExpectedOperatorCause(OperatorCause cause) {
  return cause == OperatorCause::planned || cause == OperatorCause::no_verified_patch;
}

OperatorCause causeOfNoPatch(const agents::PipelineResult& result) {
  if (result.outcome == agents::PipelineOutcome::kNotCritical) return OperatorCause::not_critical;
  switch (result.error_kind.value_or(agents::ErrorKind::kConnection)) {
    case agents::ErrorKind::kDeadline:
      return OperatorCause::deadline;
    case agents::ErrorKind::kRefusal:
    case agents::ErrorKind::kTruncated:
    case agents::ErrorKind::kInvalidAnswer:
    case agents::ErrorKind::kInvalidTree:
      return OperatorCause::invalid_answer;
    case agents::ErrorKind::kConfig:
    case agents::ErrorKind::kConnection:
    case agents::ErrorKind::kTimeout:
    case agents::ErrorKind::kHttpStatus:
    case agents::ErrorKind::kInvalidResponse:
    case agents::ErrorKind::kResponseTooLarge:
      break;
  }
  return OperatorCause::endpoint;
}

std::string describeAgentCall(const agents::AgentCall& call) {
  std::ostringstream out;
  out << call.agent;
  if (call.agent == "generator") {
    out << " [sub-goal " << call.subgoal_index + 1;
    if (call.attempt > 0) out << ", re-ask " << call.attempt;
    out << ']';
  }
  out << ": " << formatMs(call.latency_ms) << ", " << call.prompt_tokens << " + "
      << call.completion_tokens << " tokens" << (call.tokens_estimated ? " (estimated)" : "");
  if (!call.error.empty()) out << ", error: " << call.error;
  return out.str();
}

OperatorCall budgetSpent(int pipeline_runs) {
  return {OperatorCause::budget, "no patch after " + std::to_string(pipeline_runs) +
                                     " pipeline runs for this incident; stopped and waiting "
                                     "for an operator"};
}

RepairLoop::RepairLoop(const agents::Pipeline& pipeline, const bt::BehaviorTreeFactory& factory,
                       verify::VerifierSettings verifier)
    : pipeline_(pipeline), factory_(factory), verifier_(std::move(verifier)) {}

nlohmann::json toJson(const OperatorCall& call) {
  return {{"cause", toString(call.cause)}, {"message", call.message}};
}

RepairOutcome RepairLoop::run(const RepairRequest& request, const PerceiveWorld& perceive,
                              RepairListener& listener) const {
  RepairOutcome outcome;
  if (request.pipeline_runs_left <= 0) {
    outcome.operator_call = budgetSpent(request.pipeline_runs_spent);
    return outcome;
  }
  agents::PipelineInput input;
  input.frame_bgr = request.frame_bgr;
  input.failure_context = request.failure_context;
  input.operator_instruction = request.operator_instruction;
  verify::VerifierSettings verifying = verifier_;
  verifying.progress = [&listener](const std::string& line) { listener.progress(line); };
  // The attempt's report, with the operator call it ended in, if any, goes to the listener.
  const auto finishAttempt = [&](RepairAttempt& attempt, std::optional<OperatorCall> call) {
    if (call) attempt.report["operator_call"] = toJson(*call);
    listener.attemptFinished(attempt);
    outcome.operator_call = std::move(call);
  };

  while (outcome.pipeline_runs < request.pipeline_runs_left) {
    ++outcome.pipeline_runs;
    listener.pipelineRunStarting(input.frame_bgr);
    RepairAttempt attempt;
    attempt.pipeline = pipeline_.run(input);
    const agents::PipelineResult& result = attempt.pipeline;
    attempt.report = result.report.toJson();
    for (const agents::AgentCall& call : result.report.calls) {
      listener.progress(describeAgentCall(call));
    }
    if (result.outcome != agents::PipelineOutcome::kPatched) {
      finishAttempt(attempt,
                    OperatorCall{causeOfNoPatch(result), std::string("agents: ") +
                                                             agents::toString(result.outcome) +
                                                             ": " + result.reason});
      return outcome;
    }
    listener.progress("validator: patch accepted (" +
                      std::to_string(result.report.validator_messages.size()) +
                      " problems fixed by re-asks), pipeline " + formatMs(result.report.total_ms));
    if (!verifier_.enabled) {
      finishAttempt(attempt, std::nullopt);
      outcome.patch_xml = result.xml;
      return outcome;
    }
    const std::optional<verify::PerceivedWorld> world = perceive();
    if (!world) {
      finishAttempt(
          attempt,
          OperatorCall{OperatorCause::no_perception,
                       "the patch cannot be verified: no pose of the car in the map frame"});
      return outcome;
    }
    attempt.verification = verify::verifyAndTune(*world, result.xml, factory_, verifying);
    const verify::Verification& verification = *attempt.verification;
    attempt.report["verification"] = verification.toJson();
    listener.progress(verification.summary());
    if (verification.decision != verify::Decision::rejected) {
      finishAttempt(attempt, std::nullopt);
      outcome.patch_xml = verification.xml;
      return outcome;
    }
    if (outcome.pipeline_runs >= request.pipeline_runs_left) {
      finishAttempt(
          attempt,
          OperatorCall{
              OperatorCause::no_verified_patch,
              "no patch passes verification after " +
                  std::to_string(request.pipeline_runs_spent + outcome.pipeline_runs) +
                  " attempts; stopped and waiting for an operator: " + verification.reason()});
      return outcome;
    }
    finishAttempt(attempt, std::nullopt);
    input.failure_context["verification_findings"] = verification.verdict.findings();
    listener.progress("re-asking the agents with the verification's findings");
  }
  return outcome;
}

verify::VerifierSettings verifierSettings(const agents::VerificationConfig& config,
                                          const std::string& tree_path, double tick_rate_hz,
                                          const nav::InProcessSettings& services) {
  verify::VerifierSettings settings;
  settings.enabled = config.verify;
  settings.copies.copies = config.copies;
  settings.copies.seed = config.seed;
  settings.copies.unseen_traffic = config.unseen_traffic;
  settings.copies.sensor_range_m = services.simulation.lidar.max_range_m;
  settings.rollout.tree_path = tree_path;
  settings.rollout.tick_rate_hz = tick_rate_hz;
  settings.rollout.horizon_s = config.horizon_s;
  settings.rollout.services = verify::rolloutServices(services, config.rollout_batch_size);
  // A screen no cheaper than the full rollout would only double the work.
  if (config.screen_batch_size < settings.rollout.services.mppi.batch_size) {
    settings.screen_batch_size = config.screen_batch_size;
  }
  settings.audit_screen = config.audit_screen;
  settings.threads = config.threads;
  settings.max_search_candidates = config.max_search_candidates;
  return settings;
}

}  // namespace p2p::repair
