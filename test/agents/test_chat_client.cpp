#include <gtest/gtest.h>

#include <thread>

#include "fake_server.hpp"
#include "prompts_to_pavement/agents/chat_client.hpp"

namespace p2p::agents {
namespace {

using std::chrono::milliseconds;
using testing::completionBody;
using testing::errorBody;
using testing::FakeChatServer;
using testing::ScriptedReply;

const std::string kAnswer = R"({"subgoals": ["Stop."], "reasoning": "blocked"})";

ChatRequest plannerLikeRequest() {
  ChatRequest request;
  request.model = "test-model";
  request.messages = {{"system", "You are the Planner. Answer in JSON.", {}},
                      {"user", "Plan.", {}}};
  request.schema_name = "planner";
  request.schema = {
      {"type", "object"},
      {"required", {"reasoning", "subgoals"}},
      {"properties", {{"reasoning", {{"type", "string"}}}, {"subgoals", {{"type", "array"}}}}}};
  return request;
}

/// A client for `base_url` that records its retry delays instead of sleeping.
struct RecordingClient {
  explicit RecordingClient(const std::string& base_url, long total_timeout_ms = 5000)
      : client(makeConfig(base_url, total_timeout_ms)) {
    client.setSleep([this](milliseconds delay) { delays.push_back(delay); });
  }
  static EndpointConfig makeConfig(const std::string& base_url, long total_timeout_ms) {
    EndpointConfig config;
    config.base_url = base_url;
    config.api_key_env = "";
    config.connect_timeout_ms = 1000;
    config.total_timeout_ms = total_timeout_ms;
    return config;
  }
  ChatClient client;
  std::vector<milliseconds> delays;
};

// openai-python: retry n waits min(0.5 s * 2^n, 8 s) times a jitter in [0.75, 1].
void expectBackoffBounds(const std::vector<milliseconds>& delays) {
  for (size_t n = 0; n < delays.size(); ++n) {
    const double base_ms = std::min(500.0 * (1 << n), 8000.0);
    EXPECT_GE(delays[n].count(), static_cast<long>(0.75 * base_ms)) << "retry " << n;
    EXPECT_LE(delays[n].count(), static_cast<long>(base_ms)) << "retry " << n;
  }
}

TEST(ChatClient, ConnectionRefusedIsRetriedTwiceThenReported) {
  RecordingClient recorder("http://127.0.0.1:" + std::to_string(testing::unusedLoopbackPort()) +
                           "/v1");
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kConnection);
  EXPECT_EQ(result.error().attempts, 3);
  EXPECT_NE(result.error().message.find("cannot reach http://127.0.0.1:"), std::string::npos);
  ASSERT_EQ(recorder.delays.size(), 2u);
  expectBackoffBounds(recorder.delays);
}

TEST(ChatClient, TimeoutIsRetriedThenReportedAsTimeout) {
  FakeChatServer server({{200, completionBody(kAnswer), {}, 400}});
  RecordingClient recorder(server.baseUrl(), /*total_timeout_ms=*/100);
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kTimeout);
  EXPECT_EQ(result.error().attempts, 3);
  EXPECT_EQ(server.requests().size(), 3u);
  ASSERT_EQ(recorder.delays.size(), 2u);
  expectBackoffBounds(recorder.delays);
}

TEST(ChatClient, TimeoutsFireInConcurrentThreads) {
  FakeChatServer server({{200, completionBody(kAnswer), {}, 400}});
  EndpointConfig config = RecordingClient::makeConfig(server.baseUrl(), 100);
  config.max_retries = 0;
  const ChatClient client(config);
  std::vector<ErrorKind> kinds(4, ErrorKind::kConfig);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < kinds.size(); ++i) {
    threads.emplace_back([&, i] {
      const auto result = client.complete(plannerLikeRequest());
      kinds[i] = result.ok() ? ErrorKind::kConfig : result.error().kind;
    });
  }
  for (auto& thread : threads) thread.join();
  for (const ErrorKind kind : kinds) EXPECT_EQ(kind, ErrorKind::kTimeout);
}

TEST(ChatClient, TooManyRequestsHonoursRetryAfterThenSucceeds) {
  FakeChatServer server(
      {{429, errorBody("rate limited"), {{"Retry-After", "2"}}}, {200, completionBody(kAnswer)}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_TRUE(result.ok()) << result.error().describe();
  EXPECT_EQ(result->attempts, 2);
  EXPECT_EQ(result->content["subgoals"][0], "Stop.");
  ASSERT_EQ(recorder.delays.size(), 1u);
  EXPECT_EQ(recorder.delays[0], milliseconds(2000));
}

TEST(ChatClient, RetryAfterBeyondTheBoundFallsBackToBackoff) {
  FakeChatServer server({{429, errorBody("rate limited"), {{"Retry-After", "3600"}}},
                         {200, completionBody(kAnswer)}});
  RecordingClient recorder(server.baseUrl());
  ASSERT_TRUE(recorder.client.complete(plannerLikeRequest()).ok());
  ASSERT_EQ(recorder.delays.size(), 1u);
  expectBackoffBounds(recorder.delays);
}

TEST(ChatClient, ServerErrorTwiceThenSuccessUsesThreeAttempts) {
  FakeChatServer server({{500, errorBody("boom")},
                         {503, errorBody("busy")},
                         {200, completionBody(kAnswer, "stop", 120, 30)}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_TRUE(result.ok()) << result.error().describe();
  EXPECT_EQ(result->attempts, 3);
  ASSERT_TRUE(result->usage.has_value());
  EXPECT_EQ(result->usage->prompt_tokens, 120);
  EXPECT_EQ(result->usage->completion_tokens, 30);
  ASSERT_EQ(recorder.delays.size(), 2u);
  expectBackoffBounds(recorder.delays);
}

TEST(ChatClient, ServerErrorBeyondTheRetryBudgetKeepsTheServerMessage) {
  FakeChatServer server({{500, errorBody("upstream model crashed")}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kHttpStatus);
  EXPECT_EQ(result.error().http_status, 500);
  EXPECT_EQ(result.error().attempts, 3);
  EXPECT_NE(result.error().message.find("HTTP 500"), std::string::npos);
  EXPECT_NE(result.error().message.find("upstream model crashed"), std::string::npos);
  EXPECT_EQ(server.requests().size(), 3u);
  EXPECT_EQ(recorder.delays.size(), 2u);
}

TEST(ChatClient, ClientErrorIsNotRetried) {
  FakeChatServer server({{401, errorBody("Incorrect API key provided")}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kHttpStatus);
  EXPECT_EQ(result.error().http_status, 401);
  EXPECT_EQ(result.error().attempts, 1);
  EXPECT_NE(result.error().message.find("Incorrect API key provided"), std::string::npos);
  EXPECT_TRUE(recorder.delays.empty());
}

TEST(ChatClient, BodyThatIsNotJsonIsAnInvalidResponse) {
  FakeChatServer server({{200, "<html>gateway</html>"}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kInvalidResponse);
  EXPECT_NE(result.error().message.find("<html>gateway</html>"), std::string::npos);
  EXPECT_EQ(server.requests().size(), 1u);
}

TEST(ChatClient, ContentThatIsNotJsonIsReported) {
  FakeChatServer server({{200, completionBody("Sure! Here is the plan: stop.")}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kContentNotJson);
  EXPECT_NE(result.error().message.find("Here is the plan"), std::string::npos);
}

TEST(ChatClient, JsonMissingRequiredKeysNamesThem) {
  FakeChatServer server({{200, completionBody(R"({"reasoning": "x"})")}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kMissingKeys);
  EXPECT_EQ(result.error().message, "answer lacks required keys: subgoals");
}

TEST(ChatClient, FinishReasonLengthIsTruncation) {
  FakeChatServer server({{200, completionBody(R"({"reasoning": "the lane)", "length")}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kTruncated);
  EXPECT_NE(result.error().message.find("max_tokens"), std::string::npos);
}

TEST(ChatClient, RefusalIsReportedWithTheModelsWords) {
  nlohmann::json body = nlohmann::json::parse(completionBody(""));
  body["choices"][0]["message"]["content"] = nullptr;
  body["choices"][0]["message"]["refusal"] = "I can't help with that.";
  FakeChatServer server({{200, body.dump()}});
  RecordingClient recorder(server.baseUrl());
  const auto result = recorder.client.complete(plannerLikeRequest());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, ErrorKind::kRefusal);
  EXPECT_EQ(result.error().message, "model refused: I can't help with that.");
}

TEST(ChatClient, RejectedJsonSchemaFallsBackToJsonObjectAndStaysThere) {
  FakeChatServer server(
      {{400, errorBody("Invalid parameter: 'response_format' of type 'json_schema' is not "
                       "supported with this model.")},
       {200, completionBody(kAnswer)}});
  RecordingClient recorder(server.baseUrl());
  const auto first = recorder.client.complete(plannerLikeRequest());
  ASSERT_TRUE(first.ok()) << first.error().describe();
  EXPECT_TRUE(first->used_json_object_fallback);
  EXPECT_EQ(first->attempts, 2);
  EXPECT_TRUE(recorder.delays.empty());
  ASSERT_TRUE(recorder.client.complete(plannerLikeRequest()).ok());

  const auto requests = server.requests();
  ASSERT_EQ(requests.size(), 3u);
  EXPECT_EQ(requests[0]["response_format"]["type"], "json_schema");
  EXPECT_EQ(requests[0]["response_format"]["json_schema"]["strict"], true);
  EXPECT_EQ(requests[0]["response_format"]["json_schema"]["name"], "planner");
  EXPECT_EQ(requests[1]["response_format"]["type"], "json_object");
  EXPECT_EQ(requests[2]["response_format"]["type"], "json_object");
}

TEST(ChatClient, JitterScalesTheBackoffBetweenThreeQuartersAndOne) {
  const RetryPolicy policy;
  EXPECT_EQ(policy.delayFor(0, 0.0, -1, 60), milliseconds(500));
  EXPECT_EQ(policy.delayFor(1, 0.0, -1, 60), milliseconds(1000));
  EXPECT_EQ(policy.delayFor(2, 0.5, -1, 60), milliseconds(1750));
  EXPECT_EQ(policy.delayFor(6, 0.0, -1, 60), milliseconds(8000));
  EXPECT_EQ(policy.delayFor(0, 0.0, 1.5, 60), milliseconds(1500));
}

TEST(ChatClient, ImagesAreSentAsDataUrlPartsWithDetail) {
  ChatRequest request = plannerLikeRequest();
  request.messages.back().images.push_back(
      {"data:image/jpeg;base64,AAAA", 640, 360, ImageDetail::kHigh});
  const auto body = ChatClient::buildBody(request, false);
  const auto& content = body["messages"][1]["content"];
  ASSERT_EQ(content.size(), 2u);
  EXPECT_EQ(content[0]["type"], "text");
  EXPECT_EQ(content[1]["type"], "image_url");
  EXPECT_EQ(content[1]["image_url"]["url"], "data:image/jpeg;base64,AAAA");
  EXPECT_EQ(content[1]["image_url"]["detail"], "high");
  EXPECT_EQ(body["messages"][0]["content"], "You are the Planner. Answer in JSON.");
  EXPECT_EQ(body["temperature"], 0.0);
}

}  // namespace
}  // namespace p2p::agents
