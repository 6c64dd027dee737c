#pragma once

#include <httplib.h>

#include <atomic>
#include <cstddef>
#include <functional>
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
  /// > 0: announce the whole body's length, send this many bytes of it, close the connection.
  std::size_t close_after_bytes = 0;
  /// > 0: stream a chunked body of this many bytes (a JSON prefix, then filler) without ever
  /// holding it whole; streaming stops when the client goes away.
  std::size_t stream_bytes = 0;
};

/// A chat-completions body whose message content is `content` (usage only when tokens > 0).
std::string completionBody(const std::string& content, const std::string& finish_reason = "stop",
                           int prompt_tokens = 0, int completion_tokens = 0);
/// An OpenAI-style error body: {"error": {"message": ...}}.
std::string errorBody(const std::string& message);
/// A Descriptor answer: a fire truck in the ego lane 25 m ahead, critical or not.
std::string sceneAnswer(bool is_critical);

/// `POST /v1/chat/completions` on 127.0.0.1 at an ephemeral port, answering scripted replies
/// in order (the last one repeats) and recording every request body.
class FakeChatServer {
 public:
  /// Chooses the reply from the request (for concurrent requests, whose order is not fixed).
  using Responder = std::function<ScriptedReply(const nlohmann::json& request)>;

  explicit FakeChatServer(std::vector<ScriptedReply> script);
  explicit FakeChatServer(Responder responder);
  ~FakeChatServer();

  std::string baseUrl() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  std::vector<nlohmann::json> requests() const;
  /// Bytes of streamed bodies the server got to write (stream_bytes replies).
  std::size_t bytesStreamed() const { return bytes_streamed_; }

 private:
  void serve(const ScriptedReply& reply, httplib::Response& response);

  httplib::Server server_;
  Responder responder_;
  std::atomic<std::size_t> bytes_streamed_{0};
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::vector<ScriptedReply> script_;
  std::vector<nlohmann::json> requests_;
};

/// A port on 127.0.0.1 with nothing listening (bound, then released).
int unusedLoopbackPort();

}  // namespace p2p::agents::testing
