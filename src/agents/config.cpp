#include "prompts_to_pavement/agents/config.hpp"

#include "prompts_to_pavement/world/yaml_reader.hpp"

namespace p2p::agents {
namespace {

using world::yaml_reader::MapReader;

ImageDetail readDetail(const MapReader& agent, ImageDetail default_value) {
  const std::string text = agent.string("image_detail", toString(default_value));
  if (text == "low") return ImageDetail::kLow;
  if (text == "high") return ImageDetail::kHigh;
  agent.fail("image_detail", "'" + text + "', expected low or high");
}

AgentSettings readAgent(const MapReader& agents, const char* name, AgentSettings agent) {
  const auto block =
      agents.section(name, {"model", "temperature", "max_tokens", "image_detail", "image_width"});
  if (!block) return agent;
  agent.model = block->string("model", agent.model);
  agent.temperature = block->number("temperature", agent.temperature);
  agent.max_tokens = block->integer("max_tokens", agent.max_tokens);
  agent.image_detail = readDetail(*block, agent.image_detail);
  agent.image_width = block->integer("image_width", agent.image_width, 0);
  return agent;
}

EndpointConfig readEndpoint(const MapReader& top) {
  EndpointConfig endpoint;
  const auto r = top.section(
      "endpoint", {"base_url", "model", "api_key_env", "connect_timeout_ms", "total_timeout_ms",
                   "max_retries", "max_retry_after_s", "max_response_bytes"});
  if (!r) return endpoint;
  endpoint.base_url = r->string("base_url", endpoint.base_url);
  endpoint.model = r->string("model", endpoint.model);
  endpoint.api_key_env = r->string("api_key_env", endpoint.api_key_env);
  endpoint.connect_timeout_ms = r->integer("connect_timeout_ms", endpoint.connect_timeout_ms);
  endpoint.total_timeout_ms = r->integer("total_timeout_ms", endpoint.total_timeout_ms);
  endpoint.max_retries = r->integer("max_retries", endpoint.max_retries, 0);
  endpoint.max_retry_after_s = r->number("max_retry_after_s", endpoint.max_retry_after_s);
  endpoint.max_response_bytes =
      r->integer<std::size_t>("max_response_bytes", endpoint.max_response_bytes, 1);
  return endpoint;
}

PipelineSettings readPipeline(const MapReader& top) {
  PipelineSettings pipeline;
  const auto r =
      top.section("pipeline", {"max_reasks", "deadline_ms", "max_subgoals", "max_subtree_bytes",
                               "max_subtree_depth", "max_subtree_nodes", "generator_concurrency",
                               "prompts_dir", "catalog"});
  if (!r) return pipeline;
  pipeline.max_reasks = r->integer("max_reasks", pipeline.max_reasks, 0);
  pipeline.deadline_ms = r->integer("deadline_ms", pipeline.deadline_ms, 1L);
  pipeline.max_subgoals = r->integer("max_subgoals", pipeline.max_subgoals, 1);
  pipeline.max_subtree_bytes =
      r->integer<std::size_t>("max_subtree_bytes", pipeline.max_subtree_bytes, 1);
  pipeline.max_subtree_depth = r->integer("max_subtree_depth", pipeline.max_subtree_depth, 1);
  pipeline.max_subtree_nodes = r->integer("max_subtree_nodes", pipeline.max_subtree_nodes, 1);
  pipeline.generator_concurrency =
      r->integer("generator_concurrency", pipeline.generator_concurrency, 1);
  pipeline.prompts_dir = r->string("prompts_dir", pipeline.prompts_dir);
  pipeline.catalog = r->string("catalog", pipeline.catalog);
  return pipeline;
}

VerificationConfig readVerification(const MapReader& top) {
  VerificationConfig config;
  const auto r =
      top.section("verification", {"verify", "copies", "seed", "horizon_s", "rollout_batch_size",
                                   "screen_batch_size", "audit_screen", "max_search_candidates",
                                   "unseen_traffic", "threads"});
  if (!r) return config;
  config.verify = r->boolean("verify", config.verify);
  config.copies = r->integer("copies", config.copies, 1);
  config.seed = r->integer<std::uint64_t>("seed", config.seed, 0);
  config.horizon_s = r->positiveNumber("horizon_s", config.horizon_s);
  config.rollout_batch_size = r->integer("rollout_batch_size", config.rollout_batch_size, 0);
  config.screen_batch_size = r->integer("screen_batch_size", config.screen_batch_size, 0);
  config.audit_screen = r->boolean("audit_screen", config.audit_screen);
  config.max_search_candidates =
      r->integer("max_search_candidates", config.max_search_candidates, 0);
  config.unseen_traffic = r->boolean("unseen_traffic", config.unseen_traffic);
  config.threads = r->integer("threads", config.threads, 0);
  if (config.screen_batch_size > 0 && config.rollout_batch_size > 0 &&
      config.screen_batch_size >= config.rollout_batch_size) {
    r->fail("screen_batch_size", std::to_string(config.screen_batch_size) +
                                     " must be below rollout_batch_size (" +
                                     std::to_string(config.rollout_batch_size) +
                                     "): the screen is the cheaper rollout; 0 turns it off");
  }
  return config;
}

AgentsConfig readConfig(const YAML::Node& document) {
  const MapReader top(document, "", 1,
                      {"endpoint", "pipeline", "agents", "verification", "offline"});
  AgentsConfig config;
  config.endpoint = readEndpoint(top);
  config.pipeline = readPipeline(top);
  config.verification = readVerification(top);
  if (const auto offline = top.section("offline", {"port"})) {
    config.offline_port = offline->integer("port", config.offline_port, 0);
  }
  if (const auto agents = top.section("agents", {"descriptor", "planner", "generator"})) {
    AgentSettings planner_defaults;
    planner_defaults.max_tokens = 600;
    config.descriptor = readAgent(*agents, "descriptor", config.descriptor);
    config.planner = readAgent(*agents, "planner", planner_defaults);
    config.generator = readAgent(*agents, "generator", config.generator);
  }
  return config;
}

}  // namespace

const char* toString(ImageDetail detail) {
  return detail == ImageDetail::kHigh ? "high" : "low";
}

Result<AgentsConfig> loadAgentsConfig(const std::string& path) {
  const auto text = world::yaml_reader::readFile(path);
  if (!text) return Error{ErrorKind::kConfig, "cannot read agents config " + path};
  auto config = world::yaml_reader::readDocument<AgentsConfig>(*text, path, readConfig);
  if (!config) return Error{ErrorKind::kConfig, config.error()};
  return config.value();
}

}  // namespace p2p::agents
