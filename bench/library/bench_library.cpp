// The library of verified patches (docs/patch_library.md); the entry is the offline backend's
// fire-truck patch (back up, pass in the oncoming lane), as the first run stores it.
// BM_LibraryLookup10000: the nearest 3 of 10,000 entries to a fire-truck signature, with the
// library's signatures in memory (/0, as the stacks look up: the file unchanged since the last
// lookup) and with the file opened and every signature read again (/1, as after another
// process wrote it). Target: 5 ms.
// BM_LibraryReuseToSwap: from the root FAILURE of the fire-truck scene to the patch to swap
// through RepairLoop::run with the library: lookup, validation against the current catalog
// and the verification of the entry in 16 copies of the perceived world (config/agents.yaml's
// verifier), no model call. Target: 1.5 s. verification_ms is the verification's own wall
// time, other_ms the rest of the reuse (signature, lookup, reading and validating the entry).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "../fixtures/fire_truck.hpp"
#include "prompts_to_pavement/agents/bt_validator.hpp"
#include "prompts_to_pavement/library/patch_library.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/repair/repair_loop.hpp"

namespace {

using namespace p2p;
namespace fs = std::filesystem;

using bench::fireTruckWorld;
using bench::kBaselineTree;
using bench::kRoot;
constexpr const char* kFailedNode = "/MainTree/NavigateWithReplanning/FollowPath";
constexpr const char* kReason = "blocked for 5.0 s";

/// `count` entries of varied blockers, as JSON lines, the fire truck's own among them.
std::string entriesAround(const library::SceneSignature& near, int count) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> shift(-1.0, 1.0);
  std::ostringstream lines;
  for (int k = 0; k < count; ++k) {
    library::Entry entry;
    entry.patch_xml = bench::kFireTruckPatch;
    entry.catalog_version = "0000000000000000";
    entry.signature = near;
    for (library::BlockerSignature& blocker : entry.signature.blockers) {
      blocker.ahead_m += 30.0 * shift(random);
      blocker.length_m += 4.0 * shift(random);
      blocker.lateral_m += shift(random);
    }
    entry.signature.oncoming = k % 3;
    entry.verification = {{"decision", "verified"}, {"copies", 16}};
    lines << library::toJson(entry).dump() << '\n';
  }
  return lines.str();
}

void BM_LibraryLookup10000(benchmark::State& state) {
  nav::InProcessSettings full;
  const auto world = fireTruckWorld(full);
  if (!world) {
    state.SkipWithError("the fire-truck scene does not fail");
    return;
  }
  const library::SceneSignature signature = library::signatureOf(*world, kFailedNode, kReason);
  const fs::path path = fs::temp_directory_path() / "p2p_bench_library.sqlite";
  fs::remove(path);
  library::LibraryLimits limits;
  limits.max_entries = 20000;
  auto opened = library::PatchLibrary::open(path.string(), limits);
  if (!opened.library) {
    state.SkipWithError(opened.warning.c_str());
    return;
  }
  std::istringstream lines(entriesAround(signature, 10000));
  if (!opened.library->importJsonLines(lines)) {
    state.SkipWithError("the entries do not import");
    return;
  }
  const bool reread = state.range(0) == 1;
  for (auto _ : state) {
    if (reread) {
      // Opening reads every signature again, as a lookup does after another process wrote.
      opened.library.reset();
      opened = library::PatchLibrary::open(path.string(), limits);
    }
    auto found = opened.library->nearest(signature, 3, 40.0);
    benchmark::DoNotOptimize(found);
  }
  state.counters["entries"] = 10000;
  opened.library.reset();
  fs::remove(path);
}
BENCHMARK(BM_LibraryLookup10000)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Keeps the loop's latest line, to say why an entry was not reused, and the wall time of
/// the verifications of the entries tried.
class ReuseListener final : public repair::RepairListener {
 public:
  void progress(const std::string& line) override { last = line; }
  void libraryCandidateFinished(const repair::LibraryCandidateResult& candidate) override {
    if (candidate.verification) verification_ms += candidate.verification->wall_ms;
  }
  std::string last;
  double verification_ms = 0.0;
};

void BM_LibraryReuseToSwap(benchmark::State& state) {
  nav::InProcessSettings full;
  const auto world = fireTruckWorld(full);
  auto config = agents::loadAgentsConfig(kRoot + "/config/agents.yaml");
  auto prompts = agents::PromptLibrary::load(kRoot + "/prompts");
  std::ifstream catalog_file(kRoot + "/trees/catalog.xml");
  const std::string catalog((std::istreambuf_iterator<char>(catalog_file)), {});
  if (!world || !config || !prompts) {
    state.SkipWithError("the scene, the configuration or the prompts do not load");
    return;
  }
  // A model server that is down: a reuse needs none.
  config->endpoint.base_url = "http://127.0.0.1:9/v1";
  bt::BehaviorTreeFactory factory;
  nav::registerNodes(factory, nullptr);
  const agents::TreeValidator validator =
      agents::makeBtValidator(factory, nav::patchValidatorOptions());
  auto pipeline =
      agents::Pipeline::create(config.value(), std::move(prompts.value()), catalog, validator);
  if (!pipeline) {
    state.SkipWithError("the pipeline does not build");
    return;
  }
  const fs::path path = fs::temp_directory_path() / "p2p_bench_reuse.sqlite";
  fs::remove(path);
  auto opened = library::PatchLibrary::open(path.string());
  if (!opened.library) {
    state.SkipWithError(opened.warning.c_str());
    return;
  }
  library::NewEntry entry;
  entry.patch_xml = bench::kFireTruckPatch;
  entry.catalog_version = library::catalogVersion(catalog);
  entry.signature = library::signatureOf(*world, kFailedNode, kReason);
  entry.verification = {{"decision", "verified"}};
  if (!opened.library->store(entry)) {
    state.SkipWithError("the entry is not stored");
    return;
  }
  repair::RepairLoop loop(
      pipeline.value(), factory,
      repair::verifierSettings(config->verification, kBaselineTree, 10.0, full));
  repair::LibrarySettings use;
  use.library = opened.library.get();
  use.validate = validator;
  use.catalog_version = entry.catalog_version;
  loop.useLibrary(use);
  repair::RepairRequest request;
  request.failure_context = {{"failed_node_path", kFailedNode}, {"reason", kReason}};
  request.pipeline_runs_left = 2;
  ReuseListener listener;
  int reused = 0;
  double wall_ms = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const repair::RepairOutcome outcome = loop.run(
        request, [&world] { return world; }, listener);
    wall_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    reused += outcome.source == repair::PatchSource::library && outcome.patched() ? 1 : 0;
  }
  if (reused != static_cast<int>(state.iterations()))
    state.SkipWithError((std::string("the entry was not reused: ") + listener.last).c_str());
  // Where the time goes: the verification's rollouts, and everything else of the reuse
  // (lookup, reading the entry, validation, the copies' set-up).
  const double iterations = static_cast<double>(state.iterations());
  state.counters["verification_ms"] = listener.verification_ms / iterations;
  state.counters["other_ms"] = (wall_ms - listener.verification_ms) / iterations;
  state.counters["threads"] = static_cast<double>(std::thread::hardware_concurrency());
  opened.library.reset();
  fs::remove(path);
}
BENCHMARK(BM_LibraryReuseToSwap)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
