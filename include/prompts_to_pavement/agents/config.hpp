#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "prompts_to_pavement/agents/error.hpp"

namespace p2p::agents {

/// OpenAI image `detail`: low sends one 512-px view, high adds 512-px tiles.
enum class ImageDetail { kLow, kHigh };

const char* toString(ImageDetail detail);

/// Where the chat-completions server is and how patiently to talk to it.
struct EndpointConfig {
  std::string base_url = "http://127.0.0.1:8765/v1";
  std::string model = "p2p-rules-v1";
  std::string api_key_env = "OPENAI_API_KEY";  ///< empty or unset variable: no Authorization
  long connect_timeout_ms = 2000;
  long total_timeout_ms = 60000;
  int max_retries = 2;            ///< retries after the first attempt
  double max_retry_after_s = 60;  ///< larger Retry-After values fall back to backoff
  /// Larger answers are refused while they arrive (the body is never buffered whole).
  std::size_t max_response_bytes = 1 << 20;
};

/// One agent's request settings; an empty model inherits the endpoint's.
struct AgentSettings {
  std::string model;
  double temperature = 0.0;
  int max_tokens = 1000;
  ImageDetail image_detail = ImageDetail::kLow;
  int image_width = 640;  ///< frames are resized to this width before encoding; 0 keeps them
};

struct PipelineSettings {
  /// Re-asks after an answer that fails its checks, shared by all three agents in one run.
  int max_reasks = 4;
  long deadline_ms = 30000;                   ///< the whole run, retries and re-asks included
  int max_subgoals = 8;                       ///< a plan needs 1..max_subgoals sub-goals
  std::size_t max_subtree_bytes = 64 * 1024;  ///< one generated subtree's XML text
  int max_subtree_depth = 12;
  int max_subtree_nodes = 200;
  int generator_concurrency = 8;  ///< Generator requests in flight at once
  std::string prompts_dir = "prompts";
  std::string catalog = "trees/catalog.xml";
};

/// Verification of a validated patch before it drives (shadow rollouts in perturbed copies
/// of the perceived world, `verify::VerifierSettings`); the `verification:` block.
struct VerificationConfig {
  bool verify = true;  ///< false swaps each validated patch unverified
  int copies = 16;
  std::uint64_t seed = 1;
  double horizon_s = 60.0;     ///< sim seconds a rollout gives the patch
  int rollout_batch_size = 0;  ///< MPPI samples per iteration in a rollout; 0: the drive's
  /// MPPI samples of the screen, a first rollout of each copy; 0: none
  /// (verify::VerifierSettings::screen_batch_size).
  int screen_batch_size = 400;
  bool audit_screen = false;      ///< also verify without the screen, to compare the decisions
  int max_search_candidates = 8;  ///< port settings tried when a copy fails
  bool unseen_traffic = true;     ///< copies add traffic from beyond the LiDAR's range
  int threads = 0;                ///< rollouts in parallel; 0: one per hardware thread
};

struct AgentsConfig {
  EndpointConfig endpoint;
  AgentSettings descriptor;
  AgentSettings planner;
  AgentSettings generator;
  PipelineSettings pipeline;
  VerificationConfig verification;
  int offline_port = 8765;

  /// The model an agent's requests name: its override or the endpoint's.
  const std::string& modelFor(const AgentSettings& agent) const {
    return agent.model.empty() ? endpoint.model : agent.model;
  }
};

/// Reads `config/agents.yaml`; relative prompts/catalog paths stay relative (callers resolve
/// them against the package root). Missing keys keep their defaults.
Result<AgentsConfig> loadAgentsConfig(const std::string& path);

}  // namespace p2p::agents
