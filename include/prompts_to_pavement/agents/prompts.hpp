#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/agents/chat_client.hpp"

namespace p2p::agents {

/// One agent's prompt files: `<name>.md` (system text, then sections after `<!-- user -->`,
/// an optional `<!-- library -->` and `<!-- repair -->` markers, in that order),
/// `<name>.examples.json` (few-shot turns) and
/// `<name>.schema.json` (the answer's JSON Schema).
struct AgentPrompt {
  std::string name;
  std::string system_template;
  std::string user_template;
  std::string repair_template;  ///< empty for agents without a repair turn
  /// Put before the user turn when the request carries earlier patches (the Generator's
  /// `{{patches}}`); empty for agents that are never shown any.
  std::string library_template;
  std::vector<ChatMessage> examples;
  nlohmann::json schema;
};

/// The three agents' prompts, loaded from a folder (normally `prompts/`).
struct PromptLibrary {
  AgentPrompt descriptor;
  AgentPrompt planner;
  AgentPrompt generator;

  static Result<PromptLibrary> load(const std::string& directory);
};

/// Replaces each `{{key}}` by its value; unknown placeholders are an error naming them.
Result<std::string> fillTemplate(const std::string& text,
                                 const std::map<std::string, std::string>& values);

}  // namespace p2p::agents
