// p2p_offline_agents [--port N] [--config config/agents.yaml]
// Serves the rule-based reference backend (no neural model) as an OpenAI-compatible
// chat-completions endpoint on 127.0.0.1 until SIGINT or SIGTERM.

#include <csignal>
#include <iostream>
#include <string>

#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/offline/backend.hpp"

namespace {

int usage() {
  std::cerr << "usage: p2p_offline_agents [--port N] [--config config/agents.yaml]\n"
               "  Rule-based reference backend (classical vision and rules, no neural model)\n"
               "  answering POST /v1/chat/completions and GET /v1/models on 127.0.0.1.\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace p2p;
  offline::OfflineSettings settings;
  std::string config_path;
  int port = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--port" && i + 1 < argc) {
      port = std::atoi(argv[++i]);
    } else if (arg == "--config" && i + 1 < argc) {
      config_path = argv[++i];
    } else {
      return usage();
    }
  }
  if (!config_path.empty()) {
    const auto config = agents::loadAgentsConfig(config_path);
    if (!config.ok()) {
      std::cerr << "p2p_offline_agents: " << config.error().describe() << "\n";
      return 1;
    }
    settings.port = config->offline_port;
  }
  if (port >= 0) settings.port = port;
  settings.log = [](const std::string& line) { std::cerr << line << std::endl; };

  // Block the stop signals before any thread starts so that only sigwait receives them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  offline::OfflineServer server(settings);
  const auto started = server.start();
  if (!started.ok()) {
    std::cerr << "p2p_offline_agents: " << started.error().describe() << "\n";
    return 1;
  }
  int received = 0;
  sigwait(&stop_signals, &received);
  std::cerr << "p2p_offline_agents: stopping on signal " << received << std::endl;
  server.stop();
  return 0;
}
