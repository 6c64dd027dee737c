#include "prompts_to_pavement/agents/prompts.hpp"

#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

namespace p2p::agents {
namespace {

constexpr char kUserMarker[] = "<!-- user -->";
constexpr char kLibraryMarker[] = "<!-- library -->";
constexpr char kRepairMarker[] = "<!-- repair -->";

Result<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{ErrorKind::kConfig, "cannot read prompt file " + path};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string trimNewlines(const std::string& text) {
  const auto first = text.find_first_not_of("\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of("\r\n") - first + 1);
}

// Splits `text` at `marker`: the part before stays in `text`, the part after is returned.
std::string splitAt(std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  if (at == std::string::npos) return "";
  std::string after = text.substr(at + marker.size());
  text.erase(at);
  return trimNewlines(after);
}

/// The placeholders each section of an agent's prompt may hold: what its requests fill in
/// (agents.cpp). A prompt that holds another fails to load, before any incident needs it.
struct SectionPlaceholders {
  const char* section;
  const std::string AgentPrompt::*text;
  std::set<std::string> allowed;
};

std::vector<SectionPlaceholders> placeholdersOf(const std::string& agent) {
  const bool generator = agent == "generator";
  std::set<std::string> user{"failure_context"};
  if (agent == "planner") user = {"scene", "failure_context", "operator_instruction"};
  if (generator) user = {"subgoal"};
  return {{"system", &AgentPrompt::system_template,
           generator ? std::set<std::string>{"catalog"} : std::set<std::string>{}},
          {"user", &AgentPrompt::user_template, user},
          {"library", &AgentPrompt::library_template,
           generator ? std::set<std::string>{"patches"} : std::set<std::string>{}},
          {"repair", &AgentPrompt::repair_template, {"problems"}}};
}

/// Why `prompt` holds a placeholder its requests never fill, or nullopt.
std::optional<std::string> unknownPlaceholder(const AgentPrompt& prompt, const std::string& file) {
  for (const SectionPlaceholders& section : placeholdersOf(prompt.name)) {
    const std::string& text = prompt.*section.text;
    for (auto open = text.find("{{"); open != std::string::npos; open = text.find("{{", open + 2)) {
      const auto close = text.find("}}", open);
      if (close == std::string::npos) break;
      const std::string key = text.substr(open + 2, close - open - 2);
      if (section.allowed.count(key) == 0) {
        std::string known;
        for (const std::string& allowed : section.allowed) {
          known += (known.empty() ? "" : ", ") + ("{{" + allowed + "}}");
        }
        return file + ": the " + section.section + " section holds {{" + key +
               "}}, which its requests never fill (" +
               (known.empty() ? "it may hold none" : "it may hold " + known) + ")";
      }
    }
  }
  return std::nullopt;
}

Result<AgentPrompt> loadAgent(const std::string& directory, const std::string& name) {
  AgentPrompt prompt;
  prompt.name = name;
  const std::string base = directory + "/" + name;
  auto markdown = readFile(base + ".md");
  if (!markdown.ok()) return markdown.error();
  std::string text = markdown.value();
  prompt.repair_template = splitAt(text, kRepairMarker);
  prompt.library_template = splitAt(text, kLibraryMarker);
  prompt.user_template = splitAt(text, kUserMarker);
  prompt.system_template = trimNewlines(text);
  if (prompt.user_template.empty()) {
    return Error{ErrorKind::kConfig, base + ".md has no '" + kUserMarker + "' section"};
  }
  if (const auto unknown = unknownPlaceholder(prompt, base + ".md")) {
    return Error{ErrorKind::kConfig, *unknown};
  }

  auto schema_text = readFile(base + ".schema.json");
  if (!schema_text.ok()) return schema_text.error();
  prompt.schema = nlohmann::json::parse(schema_text.value(), nullptr, false);
  if (prompt.schema.is_discarded() || !prompt.schema.is_object()) {
    return Error{ErrorKind::kConfig, base + ".schema.json is not a JSON object"};
  }

  auto examples_text = readFile(base + ".examples.json");
  if (!examples_text.ok()) return examples_text.error();
  const auto examples = nlohmann::json::parse(examples_text.value(), nullptr, false);
  if (!examples.is_array()) {
    return Error{ErrorKind::kConfig, base + ".examples.json must be an array of {role, content}"};
  }
  for (size_t i = 0; i < examples.size(); ++i) {
    const auto& turn = examples[i];
    if (!turn.is_object() || !turn.contains("role") || !turn.contains("content") ||
        !turn["role"].is_string()) {
      return Error{ErrorKind::kConfig, base + ".examples.json[" + std::to_string(i) +
                                           "]: expected {\"role\": ..., \"content\": ...}"};
    }
    const auto& content = turn["content"];
    prompt.examples.push_back(
        ChatMessage{turn["role"].get<std::string>(),
                    content.is_string() ? content.get<std::string>() : content.dump(),
                    {}});
  }
  return prompt;
}

}  // namespace

Result<PromptLibrary> PromptLibrary::load(const std::string& directory) {
  PromptLibrary library;
  for (auto [name, target] :
       {std::pair{"descriptor", &library.descriptor}, std::pair{"planner", &library.planner},
        std::pair{"generator", &library.generator}}) {
    auto prompt = loadAgent(directory, name);
    if (!prompt.ok()) return prompt.error();
    // Every agent's answer can be re-asked.
    if (prompt->repair_template.empty()) {
      return Error{ErrorKind::kConfig,
                   directory + "/" + name + ".md has no '" + kRepairMarker + "' section"};
    }
    *target = std::move(prompt).value();
  }
  return library;
}

Result<std::string> fillTemplate(const std::string& text,
                                 const std::map<std::string, std::string>& values) {
  std::string out;
  size_t position = 0;
  while (true) {
    const auto open = text.find("{{", position);
    if (open == std::string::npos) break;
    const auto close = text.find("}}", open);
    if (close == std::string::npos) break;
    const std::string key = text.substr(open + 2, close - open - 2);
    const auto value = values.find(key);
    if (value == values.end()) {
      return Error{ErrorKind::kConfig, "prompt placeholder {{" + key + "}} has no value"};
    }
    out += text.substr(position, open - position) + value->second;
    position = close + 2;
  }
  return out + text.substr(position);
}

}  // namespace p2p::agents
