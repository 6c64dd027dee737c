#pragma once

#include <iosfwd>
#include <memory>
#include <string>

#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/offline/backend.hpp"
#include "prompts_to_pavement/world/result.hpp"

namespace p2p::runner {

/// The chat-completions endpoint a headless run talks to. A configured server is used as
/// it is. When the configuration names the offline backend's default address
/// (http://127.0.0.1:<offline_port>/v1), the rule-based offline backend is started in this
/// process on a free loopback port for the life of the Endpoint: a fresh machine needs no
/// server of its own, and runs side by side never share one.
class Endpoint {
 public:
  /// Points `config.endpoint.base_url` at the endpoint to use.
  static world::Result<std::unique_ptr<Endpoint>> ensure(agents::AgentsConfig& config,
                                                         std::ostream& log);
  const std::string& baseUrl() const { return base_url_; }
  bool runsOfflineBackendInProcess() const { return server_ != nullptr; }

 private:
  std::string base_url_;
  std::unique_ptr<offline::OfflineServer> server_;
};

}  // namespace p2p::runner
