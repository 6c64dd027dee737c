#include "prompts_to_pavement/runner/endpoint.hpp"

#include <ostream>

namespace p2p::runner {
namespace {

std::string offlineDefaultUrl(int port) {
  return "http://127.0.0.1:" + std::to_string(port) + "/v1";
}

}  // namespace

world::Result<std::unique_ptr<Endpoint>> Endpoint::ensure(agents::AgentsConfig& config,
                                                          std::ostream& log) {
  auto endpoint = std::unique_ptr<Endpoint>(new Endpoint());
  if (config.endpoint.base_url != offlineDefaultUrl(config.offline_port)) {
    endpoint->base_url_ = config.endpoint.base_url;
    return endpoint;
  }
  offline::OfflineSettings settings;
  settings.port = 0;
  endpoint->server_ = std::make_unique<offline::OfflineServer>(settings);
  const auto port = endpoint->server_->start();
  if (!port) {
    return world::Error{"cannot start the offline rule-based backend: " + port.error().describe()};
  }
  endpoint->base_url_ = endpoint->server_->baseUrl();
  config.endpoint.base_url = endpoint->base_url_;
  log << "agents endpoint: offline rule-based reference backend (" << offline::kModelName
      << ", no neural model) started in process at " << endpoint->base_url_ << '\n';
  return endpoint;
}

}  // namespace p2p::runner
