#pragma once

/// The repair loop both stacks run on a failure: the agent pipeline, then the verification
/// (and tuning) of its patch, the findings of a rejected patch back to the agents while the
/// incident's budget lasts, and either a patch to swap or an operator call with its cause.
/// The headless runner and the ROS trigger keep only their I/O: where the frame, the failure
/// and the perceived world come from, and where progress, reports and the patch go.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/agents/pipeline.hpp"
#include "prompts_to_pavement/agents/subtree.hpp"
#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/library/patch_library.hpp"
#include "prompts_to_pavement/nav/in_process_services.hpp"
#include "prompts_to_pavement/verify/perceived_world.hpp"
#include "prompts_to_pavement/verify/verifier.hpp"

namespace p2p::repair {

/// Why the operator is called instead of a swap. Only `planned` and `no_verified_patch` are
/// the answers of a working stack to a road it cannot pass; the others say that a part
/// failed.
enum class OperatorCause {
  planned,            ///< the patch itself asks for the operator (RequestOperator), as planned
  no_verified_patch,  ///< every patch of the incident's budget failed verification
  not_critical,       ///< the Descriptor judged the scene not critical, so nothing was planned
  endpoint,           ///< the model server could not be reached or kept failing
  invalid_answer,     ///< answers stayed invalid after the re-asks
  deadline,           ///< the pipeline's deadline passed
  budget,             ///< the incident's pipeline runs were used up before this failure
  no_perception,      ///< the patch cannot be verified: the car's pose is unknown
};

const char* toString(OperatorCause cause);

/// True for the causes a scenario's `expect: operator` accepts: planned, no_verified_patch.
bool isExpectedOperatorCause(OperatorCause cause);

/// The cause of a pipeline run that returned no patch, from its outcome and error kind.
OperatorCause causeOfNoPatch(const agents::PipelineResult& result);

struct OperatorCall {
  OperatorCause cause = OperatorCause::endpoint;
  std::string message;
};

/// {"cause": .., "message": ..}, as reports carry it.
nlohmann::json toJson(const OperatorCall& call);

struct RepairRequest {
  cv::Mat frame_bgr;  ///< what the Descriptor sees
  /// FailureContext::toJson(), or instructionOnlyContext() for an instruction alone.
  nlohmann::json failure_context = nlohmann::json::object();
  std::string operator_instruction;
  /// The incident's budget (IncidentBudget): runs used before this request, and left.
  int pipeline_runs_spent = 0;
  int pipeline_runs_left = 0;
  /// Library entries not to try again: their reuse ended badly in this incident.
  std::vector<std::int64_t> library_excluded;
};

/// Where a swapped patch came from: the agents, or the library of verified patches.
enum class PatchSource { agents, library };
const char* toString(PatchSource source);

/// One pipeline run and, when it returned a patch and verification is on, its verification.
struct RepairAttempt {
  agents::PipelineResult pipeline;
  std::optional<verify::Verification> verification;
  /// The run's report (agents::RunReport::toJson) with its `verification` section and, when
  /// the repair ended in an operator call after this run, its `operator_call`.
  nlohmann::json report;
};

struct RepairOutcome {
  /// The patch to swap (verified, or tuned, when verification is on); empty: none.
  std::string patch_xml;
  std::optional<OperatorCall> operator_call;
  int pipeline_runs = 0;
  PatchSource source = PatchSource::agents;
  /// The library entry swapped (source library), with what generating it had cost.
  std::optional<std::int64_t> library_entry;
  int tokens_saved = 0;
  double generation_ms_saved = 0.0;
  /// The agents' verified patch, stored in the library once it has reached its goal
  /// (RepairLoop::patchEnded); unset without a library or for an unresolved patch.
  std::optional<library::NewEntry> to_store;

  bool patched() const { return !patch_xml.empty(); }
};

/// One library entry tried before the agents: its verification in the world at hand.
struct LibraryCandidateResult {
  std::int64_t entry = 0;
  double distance = 0.0;
  std::optional<verify::Verification> verification;  ///< unset: invalid against the catalog
  bool swapped = false;
  /// {"source": "library", "library": {entry, distance, ...}, "verification": ...}
  nlohmann::json report;
};

/// Where the loop's progress goes: the runner's timeline and run folder, the trigger's log
/// and /agents/report.
class RepairListener {
 public:
  virtual ~RepairListener() = default;
  /// One line as it happens: each agent call, the validator's acceptance, the verification's
  /// progress and summary, a re-ask, an operator call.
  virtual void progress(const std::string& line) = 0;
  /// Before each pipeline run, with the frame the Descriptor gets.
  virtual void pipelineRunStarting(const cv::Mat& /*frame*/) {}
  /// After each pipeline run and its verification.
  virtual void attemptFinished(const RepairAttempt& /*attempt*/) {}
  /// After each library entry tried, swapped or not.
  virtual void libraryCandidateFinished(const LibraryCandidateResult& /*candidate*/) {}
};

/// The library of verified patches as the loop uses it (docs/patch_library.md).
struct LibrarySettings {
  library::PatchLibrary* library = nullptr;  ///< not owned; null: no library
  /// The current catalog's validator (the pipeline's), and its version.
  agents::TreeValidator validate;
  std::string catalog_version;
  /// The nearest entries verified at most, and how far a candidate may be.
  int candidates = 3;
  double max_distance = 40.0;
};

/// What the car perceives now, for a verification; nullopt when it cannot be known.
using PerceiveWorld = std::function<std::optional<verify::PerceivedWorld>()>;

/// One line for an agent call: agent (generator: sub-goal, re-ask), latency and tokens, each
/// token count labelled estimated where the server sent no usage, the error if any.
std::string describeAgentCall(const agents::AgentCall& call);

/// The operator call once the incident's budget is spent.
OperatorCall budgetSpent(int pipeline_runs);

class RepairLoop {
 public:
  /// `factory` has the node models the verification's rollouts build; `verifier.enabled`
  /// false swaps validated patches unverified.
  RepairLoop(const agents::Pipeline& pipeline, const bt::BehaviorTreeFactory& factory,
             verify::VerifierSettings verifier);

  /// Runs the pipeline up to `request.pipeline_runs_left` times: a patch that verification
  /// rejects sends its findings (`verification_findings` in the failure context) to the next
  /// run; a run without a patch ends the loop.
  /// With a library (useLibrary), a failure first tries the nearest entries, each
  /// validated against the current catalog and verified in the perceived world as a
  /// generated patch is; the first that verifies is swapped with no pipeline run. When none
  /// does, the valid ones go to the Generator as examples (`library_examples` in the
  /// attempts' reports).
  RepairOutcome run(const RepairRequest& request, const PerceiveWorld& perceive,
                    RepairListener& listener) const;

  /// Looks patches up in `settings.library` before the agents and stores the agents'
  /// verified patches that reach their goal. Never used while verification is off: a
  /// reused patch is never swapped unverified.
  void useLibrary(LibrarySettings settings);
  bool usesLibrary() const { return library_.library != nullptr; }

  /// What patchEnded did: a line for the log (empty when the library had nothing to do with
  /// the patch) and the entry it stored, if any.
  struct LibraryUpdate {
    std::string line;
    std::optional<std::int64_t> stored;
  };
  /// How the patch `outcome` swapped ended: a reuse is counted (a bad ending demotes the
  /// entry, repeated ones retire it), an agents' patch that succeeded is stored. Collisions
  /// since the swap end it as a collision, whatever else ended it. A library that cannot be
  /// written gives a warning line and loses nothing it held.
  LibraryUpdate patchEnded(const RepairOutcome& outcome, library::ReuseEnding ending,
                           const std::string& detail, std::size_t collisions_since_swap) const;

  bool verifies() const { return verifier_.enabled; }

 private:
  /// What the library made of a failure: the entry to swap, or the entries that were tried
  /// and did not verify (valid against the catalog), nearest first: the Generator's examples.
  struct LibraryLookup {
    std::optional<RepairOutcome> reused;
    std::vector<std::int64_t> example_entries;
    std::vector<std::string> examples;
  };
  LibraryLookup reuseFromLibrary(const RepairRequest& request, const PerceiveWorld& perceive,
                                 const verify::VerifierSettings& verifying,
                                 RepairListener& listener) const;

  const agents::Pipeline& pipeline_;
  const bt::BehaviorTreeFactory& factory_;
  verify::VerifierSettings verifier_;
  LibrarySettings library_;
};

/// The verifier as the `verification:` block of the agents configuration sets it, rolling
/// out `tree_path` ticked at `tick_rate_hz` over in-process `services` (the stack's own
/// vehicle, controller, monitor and perception; the LiDAR's range bounds what is seen, so
/// the copies' unseen traffic starts beyond it).
verify::VerifierSettings verifierSettings(const agents::VerificationConfig& config,
                                          const std::string& tree_path, double tick_rate_hz,
                                          const nav::InProcessSettings& services);

}  // namespace p2p::repair
