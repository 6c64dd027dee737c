// Agents pipeline benchmarks: per-scene overhead without model time, the whole pipeline on
// the offline reference backend, and the tokens the shipped prompts cost per scene.
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>

#include "../../test/offline/rendered_frames.hpp"
#include "prompts_to_pavement/agents/bt_validator.hpp"
#include "prompts_to_pavement/agents/pipeline.hpp"
#include "prompts_to_pavement/nav/catalog.hpp"
#include "prompts_to_pavement/nav/grounded_context.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/offline/backend.hpp"
#include "prompts_to_pavement/sim/lidar.hpp"

// Last: <httplib.h> brings <resolv.h>, whose `_res` macro breaks Eigen headers after it.
#include <httplib.h>

namespace {

using namespace p2p;

/// A chat-completions server on loopback whose answer bodies come from `answer`.
class BenchServer {
 public:
  using Answer = std::function<std::string(const nlohmann::json& request)>;

  explicit BenchServer(Answer answer) : answer_(std::move(answer)) {
    server_.Post("/v1/chat/completions", [this](const httplib::Request& in,
                                                httplib::Response& out) {
      out.set_content(answer_(nlohmann::json::parse(in.body, nullptr, false)), "application/json");
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~BenchServer() {
    server_.stop();
    thread_.join();
  }
  std::string baseUrl() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

 private:
  Answer answer_;
  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
};

std::string completionBody(const std::string& content) {
  return nlohmann::json{{"object", "chat.completion"},
                        {"model", "replay"},
                        {"choices",
                         {{{"index", 0},
                           {"message", {{"role", "assistant"}, {"content", content}}},
                           {"finish_reason", "stop"}}}}}
      .dump();
}

struct Fixture {
  Fixture() {
    nav::registerNodes(factory, nullptr);
    catalog = nav::catalogXml();
    prompts = agents::PromptLibrary::load(std::string(P2P_SOURCE_DIR) + "/prompts").value();
    // The frame and the grounded context a car 25 m behind the fire truck sends.
    const auto sensed = offline::testing::senseScenarioFile(
        std::string(P2P_SOURCE_DIR) + "/config/scenarios/fire_truck_blockage.yaml", 25.0,
        sim::CameraModel::withResolution(640, 360));
    nav::RoadPerception perception(sensed.road, sensed.own_direction, world::VehicleParams{}, 0.0);
    perception.setScanHits(geometry::position(sensed.vehicle_pose), sensed.scan_hits, 0.0,
                           sim::LidarConfig{}.max_range_m);
    const std::string reason = "no path to the goal within the lane policy keep_lane";
    input.frame_bgr = sensed.frame;
    input.failure_context = {
        {"failed_node", "MainTree/NavigateRecovery/ComputePathToPose"},
        {"reason", reason},
        {"grounded", nav::groundedContext(perception, sensed.vehicle_pose, reason)}};
  }

  agents::Pipeline pipeline(const std::string& base_url, const std::string& model) const {
    agents::AgentsConfig config;
    config.endpoint.base_url = base_url;
    config.endpoint.model = model;
    config.endpoint.api_key_env = "";
    return agents::Pipeline::create(config, prompts, catalog, agents::makeBtValidator(factory))
        .value();
  }

  bt::BehaviorTreeFactory factory;
  std::string catalog;
  agents::PromptLibrary prompts;
  agents::PipelineInput input;
};

const Fixture& fixture() {
  static const Fixture instance;
  return instance;
}

offline::OfflineServer& offlineServer() {
  static offline::OfflineServer* server = [] {
    offline::OfflineSettings settings;
    settings.port = 0;
    auto* made = new offline::OfflineServer(settings);
    made->start();
    return made;
  }();
  return *server;
}

using Clock = std::chrono::steady_clock;

/// Runs the pipeline once per iteration; ms_per_scene is wall time (the servers' threads
/// included), which CPU time of this thread would miss.
agents::PipelineResult runScenes(benchmark::State& state, const agents::Pipeline& pipeline,
                                 const agents::PipelineInput& input) {
  agents::PipelineResult last;
  const auto start = Clock::now();
  for (auto _ : state) {
    last = pipeline.run(input);
    benchmark::DoNotOptimize(last.xml);
  }
  const double total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  state.counters["ms_per_scene"] = total_ms / static_cast<double>(state.iterations());
  if (last.outcome != agents::PipelineOutcome::kPatched) state.SkipWithError(last.reason.c_str());
  return last;
}

// Everything but the model's time: image encode, prompt build, loopback HTTP, JSON parse,
// validation. The model's answers are the offline backend's, recorded once and replayed.
void BM_AgentsPipelineOverhead(benchmark::State& state) {
  const Fixture& f = fixture();
  agents::PipelineResult recorded =
      f.pipeline(offlineServer().baseUrl(), offline::kModelName).run(f.input);
  std::vector<std::string> bodies;
  for (const auto& call : recorded.report.calls)
    bodies.push_back(completionBody(call.output.dump()));
  // Generator requests run concurrently, so their answers may come back to other sub-goals;
  // each is a valid subtree, which is all the overhead measurement needs.
  std::atomic<size_t> next{0};
  BenchServer replay([&](const nlohmann::json&) { return bodies[next++ % bodies.size()]; });
  runScenes(state, f.pipeline(replay.baseUrl(), "replay"), f.input);
}
BENCHMARK(BM_AgentsPipelineOverhead)->Unit(benchmark::kMillisecond);

// The whole pipeline against the offline reference backend (vision and rules included).
void BM_AgentsPipelineOffline(benchmark::State& state) {
  const Fixture& f = fixture();
  runScenes(state, f.pipeline(offlineServer().baseUrl(), offline::kModelName), f.input);
}
BENCHMARK(BM_AgentsPipelineOffline)->Unit(benchmark::kMillisecond);

// Six sub-goals against a model that takes 1 s per Generator answer: the requests run
// concurrently, so a scene costs about one model latency rather than six.
void BM_AgentsSixSubgoalsAgainstASlowGenerator(benchmark::State& state) {
  const Fixture& f = fixture();
  const std::string scene = f.pipeline(offlineServer().baseUrl(), offline::kModelName)
                                .run(f.input)
                                .report.calls.front()
                                .output.dump();
  nlohmann::json plan = {{"reasoning", "six steps"}, {"subgoals", nlohmann::json::array()}};
  for (int i = 1; i <= 6; ++i) plan["subgoals"].push_back("Wait " + std::to_string(i) + " s.");
  BenchServer slow([&](const nlohmann::json& request) {
    const std::string system = request["messages"][0]["content"];
    if (system.find("You are the Descriptor") != std::string::npos) return completionBody(scene);
    if (system.find("You are the Planner") != std::string::npos) {
      return completionBody(plan.dump());
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    return completionBody(
        nlohmann::json{{"xml", "<BehaviorTree ID=\"W\"><Wait wait_duration=\"1\"/></BehaviorTree>"}}
            .dump());
  });
  runScenes(state, f.pipeline(slow.baseUrl(), "slow"), f.input);
}
BENCHMARK(BM_AgentsSixSubgoalsAgainstASlowGenerator)->Unit(benchmark::kMillisecond)->Iterations(2);

// Prompt + completion tokens of one fire-truck scene with the shipped prompts, estimated as
// gpt-4o-mini would bill them (text at about 4 characters per token, low-detail 640x360
// frame: 2,833 image tokens): the offline backend has no tokenizer and sends no `usage`.
void BM_AgentsTokensPerScene(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto last = runScenes(state, f.pipeline(offlineServer().baseUrl(), "gpt-4o-mini"), f.input);
  if (!last.report.anyTokensEstimated()) state.SkipWithError("expected estimated token counts");
  state.counters["tokens_per_scene_estimated"] = last.report.totalTokens();
}
BENCHMARK(BM_AgentsTokensPerScene)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
