// Cost of one tick per node on a 1,000-node tree of Sequences, Fallbacks and Parallels over trivial leaves.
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

void BM_TickPerNode(benchmark::State& state) {
  constexpr int kNodes = 1000;
  std::mt19937 rng(42);
  const std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)" +
                          buildSubtree(kNodes, true, 0, rng) + "</BehaviorTree></root>";
  Factory factory;
  auto tree = factory.createTreeFromText(xml);
  if (tree.nodeCount() != kNodes) {
    state.SkipWithError("the generated tree does not have 1000 nodes");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.tickOnce());
  }
  // reported as time per node tick
  state.counters["per_node"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kNodes,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TickPerNode);

}  // namespace

BENCHMARK_MAIN();
