#include "prompts_to_pavement/agents/config.hpp"

#include <algorithm>
#include <iterator>

#include <yaml-cpp/yaml.h>

namespace p2p::agents {
namespace {

template <typename T>
void readIfPresent(const YAML::Node& node, const char* key, T& target) {
  if (node && node[key]) target = node[key].as<T>();
}

Result<ImageDetail> parseDetail(const std::string& text, const std::string& where) {
  if (text == "low") return ImageDetail::kLow;
  if (text == "high") return ImageDetail::kHigh;
  return Error{ErrorKind::kConfig, where + ": image_detail '" + text + "', expected low or high"};
}

Result<AgentSettings> readAgent(const YAML::Node& agents, const char* name, AgentSettings agent,
                                const std::string& path) {
  const YAML::Node node = agents ? agents[name] : YAML::Node();
  if (!node) return agent;
  readIfPresent(node, "model", agent.model);
  readIfPresent(node, "temperature", agent.temperature);
  readIfPresent(node, "max_tokens", agent.max_tokens);
  readIfPresent(node, "image_width", agent.image_width);
  if (node["image_detail"]) {
    auto detail = parseDetail(node["image_detail"].as<std::string>(), path + ": agents." + name);
    if (!detail.ok()) return detail.error();
    agent.image_detail = detail.value();
  }
  return agent;
}

/// The `verification:` block; its keys are checked, so a misspelt one is an error rather
/// than a verification silently left at its default.
Result<VerificationConfig> readVerification(const YAML::Node& node, const std::string& path) {
  VerificationConfig config;
  if (!node) return config;
  static const char* const kKeys[] = {"verify",
                                      "copies",
                                      "seed",
                                      "horizon_s",
                                      "rollout_batch_size",
                                      "screen_batch_size",
                                      "audit_screen",
                                      "max_search_candidates",
                                      "unseen_traffic",
                                      "threads"};
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      return Error{ErrorKind::kConfig, path + ": verification." + key +
                                           ": unknown key (expected verify, copies, seed, "
                                           "horizon_s, rollout_batch_size, "
                                           "screen_batch_size, audit_screen, "
                                           "max_search_candidates, unseen_traffic, threads)"};
    }
  }
  readIfPresent(node, "verify", config.verify);
  readIfPresent(node, "copies", config.copies);
  readIfPresent(node, "seed", config.seed);
  readIfPresent(node, "horizon_s", config.horizon_s);
  readIfPresent(node, "rollout_batch_size", config.rollout_batch_size);
  readIfPresent(node, "screen_batch_size", config.screen_batch_size);
  readIfPresent(node, "audit_screen", config.audit_screen);
  readIfPresent(node, "max_search_candidates", config.max_search_candidates);
  readIfPresent(node, "unseen_traffic", config.unseen_traffic);
  readIfPresent(node, "threads", config.threads);
  if (config.copies < 1 || config.horizon_s <= 0.0 || config.rollout_batch_size < 0 ||
      config.screen_batch_size < 0 || config.max_search_candidates < 0 || config.threads < 0) {
    return Error{ErrorKind::kConfig,
                 path +
                     ": verification.copies must be >= 1, horizon_s > 0, rollout_batch_size, "
                     "screen_batch_size, max_search_candidates and threads >= 0"};
  }
  if (config.screen_batch_size > 0 && config.rollout_batch_size > 0 &&
      config.screen_batch_size >= config.rollout_batch_size) {
    return Error{ErrorKind::kConfig, path + ": verification.screen_batch_size (" +
                                         std::to_string(config.screen_batch_size) +
                                         ") must be below rollout_batch_size (" +
                                         std::to_string(config.rollout_batch_size) +
                                         "): the screen is the cheaper rollout; 0 turns it off"};
  }
  return config;
}

}  // namespace

const char* toString(ImageDetail detail) {
  return detail == ImageDetail::kHigh ? "high" : "low";
}

Result<AgentsConfig> loadAgentsConfig(const std::string& path) {
  AgentsConfig config;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return Error{ErrorKind::kConfig, "cannot read agents config " + path + ": " + e.what()};
  }
  try {
    const YAML::Node endpoint = root["endpoint"];
    readIfPresent(endpoint, "base_url", config.endpoint.base_url);
    readIfPresent(endpoint, "model", config.endpoint.model);
    readIfPresent(endpoint, "api_key_env", config.endpoint.api_key_env);
    readIfPresent(endpoint, "connect_timeout_ms", config.endpoint.connect_timeout_ms);
    readIfPresent(endpoint, "total_timeout_ms", config.endpoint.total_timeout_ms);
    readIfPresent(endpoint, "max_retries", config.endpoint.max_retries);
    readIfPresent(endpoint, "max_retry_after_s", config.endpoint.max_retry_after_s);
    readIfPresent(endpoint, "max_response_bytes", config.endpoint.max_response_bytes);

    const YAML::Node pipeline = root["pipeline"];
    readIfPresent(pipeline, "max_reasks", config.pipeline.max_reasks);
    readIfPresent(pipeline, "deadline_ms", config.pipeline.deadline_ms);
    readIfPresent(pipeline, "max_subgoals", config.pipeline.max_subgoals);
    readIfPresent(pipeline, "max_subtree_bytes", config.pipeline.max_subtree_bytes);
    readIfPresent(pipeline, "max_subtree_depth", config.pipeline.max_subtree_depth);
    readIfPresent(pipeline, "max_subtree_nodes", config.pipeline.max_subtree_nodes);
    readIfPresent(pipeline, "generator_concurrency", config.pipeline.generator_concurrency);
    readIfPresent(pipeline, "prompts_dir", config.pipeline.prompts_dir);
    readIfPresent(pipeline, "catalog", config.pipeline.catalog);
    readIfPresent(root["offline"], "port", config.offline_port);
    auto verification = readVerification(root["verification"], path);
    if (!verification.ok()) return verification.error();
    config.verification = verification.value();

    const YAML::Node agents = root["agents"];
    AgentSettings planner_defaults;
    planner_defaults.max_tokens = 600;
    auto descriptor = readAgent(agents, "descriptor", AgentSettings{}, path);
    auto planner = readAgent(agents, "planner", planner_defaults, path);
    auto generator = readAgent(agents, "generator", AgentSettings{}, path);
    for (const auto* agent : {&descriptor, &planner, &generator}) {
      if (!agent->ok()) return agent->error();
    }
    config.descriptor = descriptor.value();
    config.planner = planner.value();
    config.generator = generator.value();
  } catch (const YAML::Exception& e) {
    return Error{ErrorKind::kConfig, "bad value in agents config " + path + ": " + e.what()};
  }
  if (config.endpoint.max_retries < 0 || config.pipeline.max_reasks < 0) {
    return Error{ErrorKind::kConfig,
                 path + ": endpoint.max_retries and pipeline.max_reasks must be >= 0"};
  }
  const auto& pipeline = config.pipeline;
  if (pipeline.deadline_ms <= 0 || pipeline.max_subgoals < 1 || pipeline.max_subtree_depth < 1 ||
      pipeline.max_subtree_nodes < 1 || pipeline.generator_concurrency < 1 ||
      pipeline.max_subtree_bytes == 0 || config.endpoint.max_response_bytes == 0) {
    return Error{ErrorKind::kConfig,
                 path +
                     ": pipeline.deadline_ms, max_subgoals, max_subtree_bytes, "
                     "max_subtree_depth, max_subtree_nodes, generator_concurrency and "
                     "endpoint.max_response_bytes must be >= 1"};
  }
  return config;
}

}  // namespace p2p::agents
