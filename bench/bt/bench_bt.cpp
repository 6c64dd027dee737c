// Speed of the behavior-tree engine on the tree of issue 2: a root Sequence over 10
// Sequences over 10 Sequences over 9 conditions that succeed (1,011 nodes, all visited on
// every tick). Run: scripts/bench --benchmark_filter=BT
#include <benchmark/benchmark.h>

#include <time.h>

#include <string>

#include "prompts_to_pavement/bt/factory.hpp"

namespace {

using p2p::bt::BehaviorTreeFactory;
using p2p::bt::ConditionNode;
using p2p::bt::NodeStatus;
using p2p::bt::Tree;

constexpr int kTreeNodes = 1011;
constexpr int kSlotNodes = 50;

class IsReady : public ConditionNode {
 public:
  using ConditionNode::ConditionNode;

 protected:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

std::string wideTreeBody() {
  std::string body = "<Sequence>";
  for (int middle = 0; middle < 10; ++middle) {
    body += "<Sequence>";
    for (int inner = 0; inner < 10; ++inner) {
      body += "<Sequence>";
      for (int leaf = 0; leaf < 9; ++leaf) body += "<IsReady/>";
      body += "</Sequence>";
    }
    body += "</Sequence>";
  }
  return body + "</Sequence>";
}

std::string wideTreeDocument() {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"MainTree\">" + wideTreeBody() +
         "</BehaviorTree></root>";
}

// The 1,011-node tree with a <SubTree ID="AgentPatch"/> slot of 50 nodes beside it.
std::string treeWithSlotDocument() {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"MainTree\">"
         "<BehaviorTree ID=\"MainTree\"><Sequence>" +
         wideTreeBody() +
         "<SubTree ID=\"AgentPatch\"/></Sequence></BehaviorTree>"
         "<BehaviorTree ID=\"AgentPatch\"><AlwaysSuccess/></BehaviorTree></root>";
}

// 1 Sequence over 7 Sequences over 6 conditions: 50 nodes.
std::string slotPatch() {
  std::string body = "<BehaviorTree ID=\"AgentPatch\"><Sequence>";
  for (int branch = 0; branch < 7; ++branch) {
    body += "<Sequence>";
    for (int leaf = 0; leaf < 6; ++leaf) body += "<IsReady/>";
    body += "</Sequence>";
  }
  return body + "</Sequence></BehaviorTree>";
}

void registerLeaves(BehaviorTreeFactory& factory) {
  factory.registerNodeType<IsReady>("IsReady", "Always ready.");
}

// CPU time of the calling thread (what the benchmark's CPU column measures), so that the
// counters stay meaningful on a loaded machine.
double threadCpuNanoseconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e9 + static_cast<double>(now.tv_nsec);
}

double nanosecondsPer(const benchmark::State& state, double start_ns, double units_per_iteration) {
  return (threadCpuNanoseconds() - start_ns) /
         (static_cast<double>(state.iterations()) * units_per_iteration);
}

void BM_BT_Tick1011Nodes(benchmark::State& state) {
  BehaviorTreeFactory factory;
  registerLeaves(factory);
  auto tree = factory.createTreeFromText(wideTreeDocument());
  if (!tree.ok() || tree->nodeCount() != kTreeNodes) {
    state.SkipWithError(tree.errorText().c_str());
    return;
  }
  const double start = threadCpuNanoseconds();
  for (auto _ : state) benchmark::DoNotOptimize(tree->tickOnce());
  state.counters["ns_per_node"] = nanosecondsPer(state, start, kTreeNodes);
}
BENCHMARK(BM_BT_Tick1011Nodes);

void BM_BT_Load1011NodesFromXml(benchmark::State& state) {
  BehaviorTreeFactory factory;
  registerLeaves(factory);
  const std::string xml = wideTreeDocument();
  const double start = threadCpuNanoseconds();
  for (auto _ : state) {
    auto tree = factory.createTreeFromText(xml);
    if (!tree.ok()) {
      state.SkipWithError(tree.errorText().c_str());
      return;
    }
    benchmark::DoNotOptimize(tree->rootNode());
  }
  state.counters["ns_per_node"] = nanosecondsPer(state, start, kTreeNodes);
}
BENCHMARK(BM_BT_Load1011NodesFromXml);

void BM_BT_Swap50NodeSlot(benchmark::State& state) {
  BehaviorTreeFactory factory;
  registerLeaves(factory);
  auto tree = factory.createTreeFromText(treeWithSlotDocument());
  if (!tree.ok()) {
    state.SkipWithError(tree.errorText().c_str());
    return;
  }
  const std::string patch = slotPatch();
  const double start = threadCpuNanoseconds();
  for (auto _ : state) {
    auto swapped = tree->replaceSubtree("AgentPatch", patch);
    if (!swapped.ok()) {
      state.SkipWithError(swapped.errorText().c_str());
      return;
    }
  }
  if (tree->tickOnce() != NodeStatus::SUCCESS) state.SkipWithError("the swapped tree failed");
  // For the swap, ns_per_node is the time of one whole swap (as issue 2 asks).
  state.counters["ns_per_node"] = nanosecondsPer(state, start, 1.0);
  state.counters["slot_nodes"] = kSlotNodes;
}
BENCHMARK(BM_BT_Swap50NodeSlot);

}  // namespace

BENCHMARK_MAIN();
