#include "prompts_to_pavement/agents/agents.hpp"

namespace p2p::agents {
namespace {

Error contractError(const std::string& agent, const std::string& what) {
  return Error{ErrorKind::kInvalidAnswer, agent + " answer: " + what};
}

ChatRequest baseRequest(const AgentPrompt& prompt, const std::string& model,
                        const AgentSettings& settings, std::string system_text) {
  ChatRequest request;
  request.model = model;
  request.temperature = settings.temperature;
  request.max_tokens = settings.max_tokens;
  request.schema_name = prompt.name;
  request.schema = prompt.schema;
  request.messages.push_back(ChatMessage{"system", std::move(system_text), {}});
  request.messages.insert(request.messages.end(), prompt.examples.begin(), prompt.examples.end());
  return request;
}

template <typename T>
bool readField(const nlohmann::json& object, const char* key, T& target) {
  if (!object.contains(key)) return false;
  try {
    target = object[key].get<T>();
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return true;
}

}  // namespace

Result<ChatRequest> buildDescriptorRequest(const AgentPrompt& prompt, const std::string& model,
                                           const AgentSettings& settings, const ImagePart& frame,
                                           const nlohmann::json& failure_context) {
  auto user = fillTemplate(prompt.user_template, {{"failure_context", failure_context.dump()}});
  if (!user.ok()) return user.error();
  ChatRequest request = baseRequest(prompt, model, settings, prompt.system_template);
  request.messages.push_back(ChatMessage{"user", user.value(), {frame}});
  return request;
}

Result<SceneReport> parseSceneReport(const nlohmann::json& content) {
  SceneReport scene;
  const char* agent = "Descriptor";
  if (!content.contains("objects") || !content["objects"].is_array()) {
    return contractError(agent, "objects must be an array");
  }
  for (const auto& item : content["objects"]) {
    SceneObject object;
    if (!item.is_object() || !readField(item, "symbol", object.symbol)) {
      return contractError(agent, "each object needs a string symbol");
    }
    readField(item, "type", object.type);
    readField(item, "lane", object.lane);
    readField(item, "distance_m", object.distance_m);
    readField(item, "lateral_m", object.lateral_m);
    readField(item, "description", object.description);
    scene.objects.push_back(std::move(object));
  }
  scene.relations = content.value("relations", nlohmann::json::array());
  if (!readField(content, "isCritical", scene.isCritical)) {
    return contractError(agent, "isCritical must be a boolean");
  }
  if (!readField(content, "confidence", scene.confidence) || scene.confidence < 0 ||
      scene.confidence > 100) {
    return contractError(agent, "confidence must be an integer 0-100");
  }
  readField(content, "verification", scene.verification);
  readField(content, "issueExplanation", scene.issueExplanation);
  readField(content, "sceneDescription", scene.sceneDescription);
  return scene;
}

Result<ChatRequest> buildPlannerRequest(const AgentPrompt& prompt, const std::string& model,
                                        const AgentSettings& settings, const nlohmann::json& scene,
                                        const nlohmann::json& failure_context,
                                        const std::string& operator_instruction) {
  auto user = fillTemplate(
      prompt.user_template,
      {{"scene", scene.dump()},
       {"failure_context", failure_context.dump()},
       {"operator_instruction", operator_instruction.empty() ? "none" : operator_instruction}});
  if (!user.ok()) return user.error();
  ChatRequest request = baseRequest(prompt, model, settings, prompt.system_template);
  request.messages.push_back(ChatMessage{"user", user.value(), {}});
  return request;
}

Result<Plan> parsePlan(const nlohmann::json& content, int max_subgoals) {
  Plan plan;
  readField(content, "reasoning", plan.reasoning);
  if (!readField(content, "subgoals", plan.subgoals)) {
    return contractError("Planner", "subgoals must be an array of strings");
  }
  if (plan.subgoals.empty() || static_cast<int>(plan.subgoals.size()) > max_subgoals) {
    return contractError("Planner", "subgoals has " + std::to_string(plan.subgoals.size()) +
                                        " steps; a plan needs 1 to " +
                                        std::to_string(max_subgoals));
  }
  for (size_t i = 0; i < plan.subgoals.size(); ++i) {
    if (plan.subgoals[i].find_first_not_of(" \t\r\n") == std::string::npos) {
      return contractError("Planner", "subgoals[" + std::to_string(i) + "] is empty");
    }
  }
  return plan;
}

Result<ChatRequest> buildGeneratorRequest(const AgentPrompt& prompt, const std::string& model,
                                          const AgentSettings& settings,
                                          const std::string& catalog_text,
                                          const std::string& subgoal,
                                          const std::vector<std::string>& patch_examples) {
  auto system = fillTemplate(prompt.system_template, {{"catalog", catalog_text}});
  if (!system.ok()) return system.error();
  auto user = fillTemplate(prompt.user_template, {{"subgoal", subgoal}});
  if (!user.ok()) return user.error();
  std::string listed;
  std::size_t shown = 0;
  for (const std::string& xml : patch_examples) {
    if (shown == kMaxPatchExamples) break;
    if (xml.size() > kMaxPatchExampleBytes) continue;
    listed += "Patch " + std::to_string(++shown) + ":\n" + xml + "\n";
  }
  std::string text = user.value();
  if (!listed.empty() && !prompt.library_template.empty()) {
    listed.pop_back();
    auto library = fillTemplate(prompt.library_template, {{"patches", listed}});
    if (!library.ok()) return library.error();
    text = library.value() + "\n\n" + text;
  }
  ChatRequest request = baseRequest(prompt, model, settings, system.value());
  request.messages.push_back(ChatMessage{"user", text, {}});
  return request;
}

Result<ChatRequest> appendRepairTurn(const AgentPrompt& prompt, ChatRequest request,
                                     const std::string& rejected_answer,
                                     const std::vector<std::string>& problems) {
  std::string listed;
  for (const auto& problem : problems) listed += "- " + problem + "\n";
  if (!listed.empty()) listed.pop_back();
  auto repair = fillTemplate(prompt.repair_template, {{"problems", listed}});
  if (!repair.ok()) return repair.error();
  request.messages.push_back(ChatMessage{"assistant", rejected_answer, {}});
  request.messages.push_back(ChatMessage{"user", repair.value(), {}});
  return request;
}

CheckedAnswer checkGeneratorAnswer(const std::string& text, const nlohmann::json& schema) {
  const auto fenced = fencedBlock(text);
  const std::string body = fenced ? *fenced : text;
  const auto first = body.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && body[first] == '<') {
    CheckedAnswer answer;
    answer.corrections.push_back("the answer is the XML itself; taken as the xml field");
    const auto last = body.find_last_of('>');
    answer.value =
        body.substr(first, last == std::string::npos ? std::string::npos : last - first + 1);
    return answer;
  }
  CheckedAnswer answer = checkJsonAnswer(text, schema);
  if (!answer.ok()) return answer;
  std::string xml;
  if (!readField(answer.value, "xml", xml) ||
      xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    answer.problems.push_back("$.xml: must be the subtree as a non-empty string");
    return answer;
  }
  answer.value = xml;
  return answer;
}

}  // namespace p2p::agents
