#include "prompts_to_pavement/repair/repair_loop.hpp"

#include "prompts_to_pavement/library/scene_signature.hpp"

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

/// The failure of a context (FailureContext::toJson) in the library's terms, with the
/// scene the car perceives.
library::SceneSignature signatureFor(const nlohmann::json& failure_context,
                                     const verify::PerceivedWorld& world) {
  return library::signatureOf(world, failure_context.value("failed_node_path", std::string()),
                              failure_context.value("reason", std::string()));
}

/// What a library entry keeps of the verification that accepted it.
nlohmann::json acceptedVerification(const verify::Verification& verification) {
  return {{"decision", verify::toString(verification.decision)},
          {"copies", static_cast<int>(verification.verdict.copies.size())},
          {"passed", verification.verdict.passedCount()},
          {"seed", verification.seed},
          {"chosen", verification.chosen}};
}

bool verifiesForReuse(verify::Decision decision) {
  // An unresolved patch is swapped as unverified: never from the library.
  return decision == verify::Decision::verified || decision == verify::Decision::tuned;
}

}  // namespace

const char* toString(PatchSource source) {
  return source == PatchSource::library ? "library" : "agents";
}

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

void RepairLoop::useLibrary(LibrarySettings settings) {
  library_ = std::move(settings);
}

RepairLoop::LibraryLookup RepairLoop::reuseFromLibrary(const RepairRequest& request,
                                                       const PerceiveWorld& perceive,
                                                       const verify::VerifierSettings& verifying,
                                                       RepairListener& listener) const {
  LibraryLookup lookup;
  if (!verifier_.enabled) {
    listener.progress(
        "patch library: not used while verification is off (a reused patch is "
        "never swapped unverified)");
    return lookup;
  }
  const std::optional<verify::PerceivedWorld> world = perceive();
  if (!world) return lookup;
  const library::SceneSignature signature = signatureFor(request.failure_context, *world);
  const auto found = library_.library->nearest(signature, library_.candidates,
                                               library_.max_distance, request.library_excluded);
  if (!found) {
    listener.progress("patch library: " + found.error() + "; asking the agents");
    return lookup;
  }
  if (found->empty()) {
    listener.progress("patch library: no entry within distance " +
                      std::to_string(static_cast<int>(library_.max_distance)) +
                      "; asking the agents");
    return lookup;
  }
  for (const library::Candidate& candidate : found.value()) {
    const auto entry = library_.library->get(candidate.id);
    if (!entry) {
      listener.progress("patch library: " + entry.error());
      continue;
    }
    LibraryCandidateResult tried;
    tried.entry = candidate.id;
    tried.distance = candidate.distance;
    std::ostringstream label;
    label << "patch library: entry #" << candidate.id << " (distance " << std::fixed
          << std::setprecision(2) << candidate.distance << ")";
    tried.report = {{"source", toString(PatchSource::library)},
                    {"library",
                     {{"entry", candidate.id},
                      {"distance", candidate.distance},
                      {"catalog_version", entry->catalog_version},
                      {"current_catalog_version", library_.catalog_version},
                      {"tokens_saved", entry->generation_tokens},
                      {"generation_ms_saved", entry->generation_ms}}}};
    const std::vector<agents::ValidationProblem> problems =
        library_.validate ? library_.validate(entry->patch_xml)
                          : std::vector<agents::ValidationProblem>{};
    if (!problems.empty()) {
      tried.report["library"]["validation"] = problems.front().describe();
      listener.progress(label.str() +
                        " is invalid against the current catalog: " + problems.front().describe());
      listener.libraryCandidateFinished(tried);
      continue;
    }
    listener.progress(label.str() + ": verifying in the world at hand");
    tried.verification = verify::verifyAndTune(*world, entry->patch_xml, factory_, verifying);
    tried.report["verification"] = tried.verification->toJson();
    listener.progress(tried.verification->summary());
    tried.swapped = verifiesForReuse(tried.verification->decision);
    tried.report["library"]["swapped"] = tried.swapped;
    listener.libraryCandidateFinished(tried);
    if (!tried.swapped) {
      lookup.example_entries.push_back(candidate.id);
      lookup.examples.push_back(entry->patch_xml);
      continue;
    }
    RepairOutcome outcome;
    outcome.patch_xml = tried.verification->xml;
    outcome.source = PatchSource::library;
    outcome.library_entry = candidate.id;
    outcome.tokens_saved = entry->generation_tokens;
    outcome.generation_ms_saved = entry->generation_ms;
    listener.progress(label.str() + " swapped with no model call");
    lookup.reused = std::move(outcome);
    return lookup;
  }
  listener.progress("patch library: no entry verifies in the world at hand; asking the agents" +
                    std::string(lookup.examples.empty()
                                    ? ""
                                    : ", with " + std::to_string(lookup.examples.size()) +
                                          " of them as the Generator's examples"));
  return lookup;
}

RepairLoop::LibraryUpdate RepairLoop::patchEnded(const RepairOutcome& outcome,
                                                 library::ReuseEnding ending,
                                                 const std::string& detail,
                                                 std::size_t collisions_since_swap) const {
  if (!library_.library) return {};
  std::string why = detail;
  if (collisions_since_swap > 0) {
    ending = library::ReuseEnding::collision;
    why = std::to_string(collisions_since_swap) + " collision(s) since the swap; then " + detail;
  }
  if (outcome.source == PatchSource::library && outcome.library_entry) {
    const auto recorded = library_.library->recordReuse(*outcome.library_entry, ending, why);
    if (!recorded) return {"patch library: warning: " + recorded.error(), std::nullopt};
    return {"patch library: entry #" + std::to_string(*outcome.library_entry) + " reuse ended " +
                library::toString(ending) +
                (ending == library::ReuseEnding::succeeded ? "" : ": demoted"),
            std::nullopt};
  }
  if (!outcome.to_store || ending != library::ReuseEnding::succeeded) return {};
  const auto stored = library_.library->store(*outcome.to_store);
  if (!stored)
    return {"patch library: warning: the patch is not stored: " + stored.error(), std::nullopt};
  return {"patch library: stored the agents' patch as entry #" + std::to_string(stored.value()),
          stored.value()};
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
  // An operator's instruction asks for something new: the library holds repairs of failures.
  std::vector<std::int64_t> example_entries;
  if (library_.library && request.operator_instruction.empty()) {
    LibraryLookup lookup = reuseFromLibrary(request, perceive, verifying, listener);
    if (lookup.reused) return std::move(*lookup.reused);
    input.patch_examples = std::move(lookup.examples);
    example_entries = std::move(lookup.example_entries);
  }
  int generation_tokens = 0;
  double generation_ms = 0.0;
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
    attempt.report["source"] = toString(PatchSource::agents);
    if (!example_entries.empty()) attempt.report["library_examples"] = example_entries;
    generation_tokens += result.report.totalTokens();
    generation_ms += result.report.total_ms;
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
      // An operator's instruction is no repair of a failure the library could meet again.
      if (library_.library && request.operator_instruction.empty() &&
          verifiesForReuse(verification.decision)) {
        library::NewEntry entry;
        entry.patch_xml = verification.xml;
        entry.catalog_version = library_.catalog_version;
        entry.signature = signatureFor(request.failure_context, *world);
        entry.reason = request.failure_context.value("reason", std::string());
        entry.verification = acceptedVerification(verification);
        entry.generation_tokens = generation_tokens;
        entry.generation_ms = generation_ms;
        outcome.to_store = std::move(entry);
      }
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
