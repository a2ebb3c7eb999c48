// Cost of one tick per node on a 1,000-node tree of Sequences, Fallbacks and Parallels over trivial leaves,
// and on the same tree with each leaf scripted: a Precondition over a Script (or a ScriptCondition).
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "workcell/bt/factory.hpp"

namespace {

using workcell::bt::Factory;
using workcell::bt::NodeStatus;

// writes a subtree of exactly n nodes in which every node is ticked once per tick and the root returns
// `succeed`; the kind of control node cycles with depth
std::string buildSubtree(int n, bool succeed, int depth, std::mt19937& rng) {
  if (n == 1) return succeed ? "<AlwaysSuccess/>" : "<AlwaysFailure/>";
  const char* kinds[] = {"Sequence", "Fallback", "Parallel"};
  const std::string kind = kinds[depth % 3];
  // split n - 1 nodes over 2..8 children
  const int budget = n - 1;
  const int max_children = std::min(budget, 8);
  const int children = max_children <= 2 ? max_children : std::uniform_int_distribution<int>(2, max_children)(rng);
  std::vector<int> sizes(children, 1);
  for (int extra = budget - children; extra > 0; --extra) {
    sizes[std::uniform_int_distribution<int>(0, children - 1)(rng)]++;
  }
  std::string out = "<" + kind + ">";
  for (int i = 0; i < children; ++i) {
    const bool last = i == children - 1;
    bool child_succeeds;
    // every child must be ticked: Sequence and Parallel children succeed but perhaps the last, Fallback
    // children fail but perhaps the last
    if (kind == "Fallback") child_succeeds = last && succeed;
    else child_succeeds = !last || succeed;
    out += buildSubtree(sizes[i], child_succeeds, depth + 1, rng);
  }
  return out + "</" + kind + ">";
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// ticks the tree of the benchmark; scripted: every leaf becomes a Precondition over a script
void tickTree(benchmark::State& state, bool scripted) {
  constexpr int kNodes = 1000;
  std::mt19937 rng(42);
  std::string body = buildSubtree(kNodes, true, 0, rng);
  if (scripted) {
    // the same results as the plain leaves: x is 0 and y is 1 throughout
    body = replaceAll(body, "<AlwaysSuccess/>", R"(<Precondition if="x == 0"><Script code="y := x + 1"/></Precondition>)");
    body = replaceAll(body, "<AlwaysFailure/>", R"(<Precondition if="x == 0"><ScriptCondition code="y == 0"/></Precondition>)");
  }
  const std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)" + body + "</BehaviorTree></root>";
  Factory factory;
  auto tree = factory.createTreeFromText(xml);
  tree.rootBlackboard()->set<int>("x", 0);
  tree.rootBlackboard()->set<int>("y", 1);
  if (!scripted && tree.nodeCount() != kNodes) {
    state.SkipWithError("the generated tree does not have 1000 nodes");
    return;
  }
  if (tree.tickOnce() != NodeStatus::kSuccess) {
    state.SkipWithError("the tree does not succeed");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.tickOnce());
  }
  // reported as time per node tick
  state.counters["nodes"] = static_cast<double>(tree.nodeCount());
  state.counters["per_node"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(tree.nodeCount()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_TickPerNode(benchmark::State& state) { tickTree(state, false); }
BENCHMARK(BM_TickPerNode);

void BM_TickPerNodeScripted(benchmark::State& state) { tickTree(state, true); }
BENCHMARK(BM_TickPerNodeScripted);

}  // namespace

BENCHMARK_MAIN();
