#pragma once

#include <httplib.h>

#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace p2p::agents::testing {

/// One scripted answer of the fake chat-completions server.
struct ScriptedReply {
  ScriptedReply(int status_code = 200, std::string reply_body = "",
                std::map<std::string, std::string> reply_headers = {}, int delay = 0)
      : status(status_code),
        body(std::move(reply_body)),
        headers(std::move(reply_headers)),
        delay_ms(delay) {}

  int status = 200;
  std::string body;
  std::map<std::string, std::string> headers;
  int delay_ms = 0;  ///< wait before answering (timeouts)
};

/// A chat-completions body whose message content is `content` (usage only when tokens > 0).
std::string completionBody(const std::string& content, const std::string& finish_reason = "stop",
                           int prompt_tokens = 0, int completion_tokens = 0);
/// An OpenAI-style error body: {"error": {"message": ...}}.
std::string errorBody(const std::string& message);

/// `POST /v1/chat/completions` on 127.0.0.1 at an ephemeral port, answering scripted replies
/// in order (the last one repeats) and recording every request body.
class FakeChatServer {
 public:
  explicit FakeChatServer(std::vector<ScriptedReply> script);
  ~FakeChatServer();

  std::string baseUrl() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  std::vector<nlohmann::json> requests() const;

 private:
  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::vector<ScriptedReply> script_;
  std::vector<nlohmann::json> requests_;
};

/// A port on 127.0.0.1 with nothing listening (bound, then released).
int unusedLoopbackPort();

}  // namespace p2p::agents::testing
