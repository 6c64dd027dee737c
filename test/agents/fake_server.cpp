#include "fake_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>

namespace p2p::agents::testing {

std::string completionBody(const std::string& content, const std::string& finish_reason,
                           int prompt_tokens, int completion_tokens) {
  nlohmann::json body = {
      {"id", "chatcmpl-test"},
      {"object", "chat.completion"},
      {"model", "fake-model"},
      {"choices",
       {{{"index", 0},
         {"message", {{"role", "assistant"}, {"content", content}, {"refusal", nullptr}}},
         {"finish_reason", finish_reason}}}}};
  if (prompt_tokens > 0 || completion_tokens > 0) {
    body["usage"] = {{"prompt_tokens", prompt_tokens},
                     {"completion_tokens", completion_tokens},
                     {"total_tokens", prompt_tokens + completion_tokens}};
  }
  return body.dump();
}

std::string errorBody(const std::string& message) {
  return nlohmann::json{{"error", {{"message", message}, {"type", "invalid_request_error"}}}}
      .dump();
}

FakeChatServer::FakeChatServer(std::vector<ScriptedReply> script) : FakeChatServer(Responder()) {
  script_ = std::move(script);
}

FakeChatServer::FakeChatServer(Responder responder) : responder_(std::move(responder)) {
  server_.Post("/v1/chat/completions",
               [this](const httplib::Request& request, httplib::Response& response) {
                 const auto body = nlohmann::json::parse(request.body, nullptr, false);
                 ScriptedReply reply;
                 {
                   std::lock_guard<std::mutex> lock(mutex_);
                   requests_.push_back(body);
                   if (!responder_) {
                     reply = script_[std::min(requests_.size(), script_.size()) - 1];
                   }
                 }
                 if (responder_) reply = responder_(body);
                 serve(reply, response);
               });
  port_ = server_.bind_to_any_port("127.0.0.1");
  thread_ = std::thread([this] { server_.listen_after_bind(); });
  while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void FakeChatServer::serve(const ScriptedReply& reply, httplib::Response& response) {
  if (reply.delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(reply.delay_ms));
  response.status = reply.status;
  for (const auto& [name, value] : reply.headers) response.set_header(name, value);
  if (reply.close_after_bytes > 0) {
    const std::string body = reply.body;
    const std::size_t cut = std::min(reply.close_after_bytes, body.size());
    response.set_content_provider(
        body.size(), "application/json",
        [body, cut](size_t offset, size_t, httplib::DataSink& sink) {
          if (offset < cut) sink.write(body.data() + offset, cut - offset);
          return offset < cut;  // false once the cut is sent: the server drops the connection
        });
    return;
  }
  if (reply.stream_bytes > 0) {
    const std::size_t total = reply.stream_bytes;
    response.set_chunked_content_provider(
        "application/json", [this, total](size_t offset, httplib::DataSink& sink) {
          static const std::string kPrefix =
              R"({"choices": [{"message": {"role": "assistant", "content": ")";
          const std::string chunk =
              offset == 0 ? kPrefix + std::string(64 * 1024, 'x') : std::string(64 * 1024, 'x');
          if (offset >= total) {
            sink.done();
            return true;
          }
          if (!sink.is_writable() || !sink.write(chunk.data(), chunk.size())) return false;
          bytes_streamed_ += chunk.size();
          return true;
        });
    return;
  }
  response.set_content(reply.body, "application/json");
}

FakeChatServer::~FakeChatServer() {
  server_.stop();
  thread_.join();
}

std::vector<nlohmann::json> FakeChatServer::requests() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return requests_;
}

int unusedLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address));
  socklen_t length = sizeof(address);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(fd);
  return ntohs(address.sin_port);
}

std::string sceneAnswer(bool is_critical) {
  return nlohmann::json{{"objects",
                         {{{"symbol", "F1"},
                           {"type", "fire_truck"},
                           {"track", "T1"},
                           {"lane", "ego"},
                           {"distance_m", 25},
                           {"lateral_m", 0},
                           {"description", "red truck"}}}},
                        {"relations", {{{"expression", "F1 X E"}, {"meaning", "blocks"}}}},
                        {"verification", "checked"},
                        {"confidence", 90},
                        {"isCritical", is_critical},
                        {"issueExplanation", is_critical ? "ego lane blocked" : "road is open"},
                        {"sceneDescription", "two-lane road"}}
      .dump();
}

}  // namespace p2p::agents::testing
