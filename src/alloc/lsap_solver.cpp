#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "canonical.hpp"
#include "workcell/alloc/solver.hpp"

namespace workcell::alloc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRelativeTolerance = 1e-9;  // the tie tolerance of canonical.cpp
// above this many pairs a problem with more workers than tasks is transposed into a task-major copy:
// reading the worker-major matrix down its columns would miss the cache on every read
constexpr std::size_t kStridedLimit = std::size_t{1} << 16;
// from this many columns on, a search's first scan along a contiguous row takes two passes (see
// firstScan); below it, one pass with the choice of column inside costs less than the second pass
constexpr int kTwoPassColumns = 16;

/// The arrays of one solve, kept per thread and reused, so a solve allocates only what it returns.
struct Workspace {
  std::vector<double> cost;  // the dense copy, when one is made: rows x cols row-major, c + g, +inf = incapable
  std::vector<double> u;     // row duals
  std::vector<double> v;     // column duals
  std::vector<double> dist;  // shortest path cost per column in one search
  std::vector<int> path;     // the row before each column on its shortest path
  std::vector<int> remaining;  // the columns a search has not settled, packed at the front
  double largest = 0;          // max(1, max c_ij + g_i over capable pairs) when a copy found it, else 0
  std::vector<int> rowCol;
  std::vector<int> colRow;
  std::vector<int> rowsSeen;  // rows reached in one search
  std::vector<int> colsSeen;  // columns settled in one search
  std::vector<int> tightFrom;   // the tight residual graph of the uniqueness test: the rows' arcs
  std::vector<int> tightTo;
  std::vector<int> tightCol;    // the column of each row's arc
  std::vector<int> sinkTo;      // and the sink's arcs, when it has any arc in
  std::vector<int> tightStart;  // as adjacency arrays
  std::vector<int> tightAdj;
  std::vector<int> next;
  std::vector<char> state;
  std::vector<int> order;  // Tarjan's numbering, lowlinks and stack, for onCycle
  std::vector<int> low;
  std::vector<int> component;
  std::vector<unsigned char> onCycle;  // per node of the test's graph: on a tight cycle
  bool onCycleValid = false;           // whether onCycle holds the whole graph's answer

  void reset(int rows, int cols) {
    const auto n = static_cast<std::size_t>(rows);
    const auto m = static_cast<std::size_t>(cols);
    u.assign(n, 0.0);
    v.assign(m, 0.0);
    dist.resize(m);
    path.resize(m);
    remaining.resize(m);
    rowCol.assign(n, -1);
    colRow.assign(m, -1);
  }
};

Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

/// What a solve hands on to the canonical step when the tie rule runs, kept per thread.
struct AnswerBuffers {
  std::vector<double> rowPi;
  std::vector<double> colPi;
  detail::Potentials potentials;
};

AnswerBuffers& answerBuffers() {
  thread_local AnswerBuffers buffers;
  return buffers;
}

/// How the search reads entry (r, c): row-major (a dense copy, or the problem itself when workers are
/// the rows) or column-major (the problem read as it is when tasks are the rows).
template <bool kColumnMajor>
struct Matrix {
  const double* data;
  std::size_t stride;  // row length when row-major, column length when column-major
};

/// The first scan of a search along a contiguous row: dist[c] = base + line[c] - v[c] for every column
/// (summed in that order), and the smallest of them. The minimum of finite values is exact in any
/// order, so SSE2 takes two at a time where the target has it.
double firstScan(const double* line, double base, const double* v, double* dist, int cols) {
  int c = 0;
  double lowest = kInf;
#if defined(__SSE2__)
  const __m128d b = _mm_set1_pd(base);
  __m128d m0 = _mm_set1_pd(kInf);
  __m128d m1 = m0;
  for (; c + 4 <= cols; c += 4) {
    const __m128d h0 = _mm_sub_pd(_mm_add_pd(b, _mm_loadu_pd(line + c)), _mm_loadu_pd(v + c));
    const __m128d h1 = _mm_sub_pd(_mm_add_pd(b, _mm_loadu_pd(line + c + 2)), _mm_loadu_pd(v + c + 2));
    _mm_storeu_pd(dist + c, h0);
    _mm_storeu_pd(dist + c + 2, h1);
    m0 = _mm_min_pd(m0, h0);
    m1 = _mm_min_pd(m1, h1);
  }
  double pair[2];
  _mm_storeu_pd(pair, _mm_min_pd(m0, m1));
  lowest = std::min(pair[0], pair[1]);
#endif
  for (; c < cols; ++c) {
    const double here = base + line[c] - v[c];
    dist[c] = here;
    lowest = std::min(lowest, here);
  }
  return lowest;
}

/// Which column a first scan settles among those at distance lowest: the last free one if any is free
/// (a free column ends the search), else the first.
int closestColumn(const double* dist, const int* colRow, int cols, double lowest) {
  int first = -1;
  int lastFree = -1;
  auto consider = [&](int c) {
    if (colRow[c] < 0) {
      lastFree = c;
    } else if (first < 0) {
      first = c;
    }
  };
  int c = 0;
#if defined(__SSE2__)
  // four at a time, and only the columns at the minimum one by one
  const __m128d target = _mm_set1_pd(lowest);
  for (; c + 4 <= cols; c += 4) {
    const int hits = _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(dist + c), target)) |
                     (_mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(dist + c + 2), target)) << 2);
    for (int k = 0; k < 4; ++k) {
      if ((hits >> k) & 1) consider(c + k);
    }
  }
#endif
  for (; c < cols; ++c) {
    if (dist[c] == lowest) consider(c);
  }
  return lastFree >= 0 ? lastFree : first;
}

/// Shortest augmenting paths from one free row at a time (the Jonker-Volgenant/Crouse scheme), for a
/// rows x cols matrix with rows <= cols. Each search is a Dijkstra from that row alone over reduced
/// costs a - u - v and stops at the first free column it settles; a free column wins ties, so
/// searches stay short when costs tie. The caller sets the starting duals (a row or column constant
/// folded into them stands for g_i, so the matrix can be the problem's own costs).
///
/// Returns false as soon as a row reaches no free column: capability then limits the cardinality, and
/// the caller solves the problem with the general multi-source method instead (matching row by row is
/// not min-cost among maximum matchings when some row must stay out).
///
/// Invariants: a - u - v >= 0 on every pair and = 0 on matched ones; a free column's v never moves.
template <bool kColumnMajor>
bool rowByRow(Workspace& ws, const Matrix<kColumnMajor>& a, int rows, int cols) {
  double* u = ws.u.data();
  double* v = ws.v.data();
  double* dist = ws.dist.data();
  int* path = ws.path.data();
  int* remaining = ws.remaining.data();
  int* rowCol = ws.rowCol.data();
  int* colRow = ws.colRow.data();
  for (int start = 0; start < rows; ++start) {
    ws.rowsSeen.clear();
    ws.colsSeen.clear();
    int left = 0;
    double reach = 0;  // distance of the row being scanned
    int row = start;
    int sink = -1;
    while (sink < 0) {
      ws.rowsSeen.push_back(row);
      const double base = reach - u[row];
      // the row's entries, read through locals so the stores below cannot be taken to alias them
      const double* line = a.data + (kColumnMajor ? static_cast<std::size_t>(row)
                                                  : static_cast<std::size_t>(row) * a.stride);
      const std::size_t step = kColumnMajor ? a.stride : 1;
      double lowest = kInf;
      int at = -1;
      if (row == start) {
        // the first scan of a search reaches every column: it sets the distances rather than
        // lowering them, so they need no reset between searches
        if (kColumnMajor || cols < kTwoPassColumns) {
          for (int c = 0; c < cols; ++c) {
            const double here = base + line[static_cast<std::size_t>(c) * step] - v[c];
            dist[c] = here;
            path[c] = row;
            if (here < lowest || (here == lowest && colRow[c] < 0)) {
              lowest = here;
              at = c;
            }
          }
        } else {
          // in two passes: the distances and their minimum without a branch, then the column
          lowest = firstScan(line, base, v, dist, cols);
          std::fill(path, path + cols, row);
          at = closestColumn(dist, colRow, cols, lowest);
        }
      } else {
        // later scans read only the columns not settled yet, kept packed in remaining[0, left)
        int picked = -1;
        for (int k = 0; k < left; ++k) {
          const int c = remaining[k];
          const double d = base + line[static_cast<std::size_t>(c) * step] - v[c];
          double here = dist[c];
          if (d < here) {
            here = d;
            dist[c] = d;
            path[c] = row;
          }
          if (here < lowest || (here == lowest && colRow[c] < 0)) {
            lowest = here;
            at = c;
            picked = k;
          }
        }
        if (picked >= 0) remaining[picked] = remaining[--left];
      }
      if (at < 0 || lowest == kInf) return false;
      reach = lowest;
      ws.colsSeen.push_back(at);
      if (colRow[at] < 0) {
        sink = at;
      } else {
        if (row == start) {
          // the search goes on: only now is the list of unsettled columns worth building (most
          // searches end at their first scan when workers and tasks differ in number or costs tie)
          left = 0;
          for (int c = 0; c < cols; ++c) {
            if (c != at) remaining[left++] = c;
          }
        }
        row = colRow[at];
      }
    }
    // duals: every reached row and settled column moves by how much shorter its path was than reach
    u[start] += reach;
    for (std::size_t k = 1; k < ws.rowsSeen.size(); ++k) {
      const int r = ws.rowsSeen[k];
      u[r] += reach - dist[rowCol[r]];
    }
    for (const int c : ws.colsSeen) v[c] -= reach - dist[c];
    // flip the path back to the start row
    for (int c = sink;;) {
      const int r = path[c];
      colRow[c] = r;
      std::swap(rowCol[r], c);
      if (r == start) break;
    }
  }
  return true;
}

/// min over k != skip of line[k] - dual[k] (+inf when there is none). The values are finite, so the
/// minimum is exact whatever the order: SSE2 takes two at a time where the target has it, else four
/// independent scalar chains let the comparisons overlap.
double lowestExcept(const double* line, const double* dual, int count, int skip) {
#if defined(__SSE2__)
  __m128d m0 = _mm_set1_pd(kInf);
  __m128d m1 = m0;
  auto range = [&](int from, int to) {
    int k = from;
    for (; k + 4 <= to; k += 4) {
      m0 = _mm_min_pd(m0, _mm_sub_pd(_mm_loadu_pd(line + k), _mm_loadu_pd(dual + k)));
      m1 = _mm_min_pd(m1, _mm_sub_pd(_mm_loadu_pd(line + k + 2), _mm_loadu_pd(dual + k + 2)));
    }
    if (k + 2 <= to) {
      m0 = _mm_min_pd(m0, _mm_sub_pd(_mm_loadu_pd(line + k), _mm_loadu_pd(dual + k)));
      k += 2;
    }
    if (k < to) m1 = _mm_min_sd(m1, _mm_sub_sd(_mm_load_sd(line + k), _mm_load_sd(dual + k)));
  };
#else
  double m[4] = {kInf, kInf, kInf, kInf};
  auto range = [&](int from, int to) {
    int k = from;
    for (; k + 4 <= to; k += 4) {
      for (int q = 0; q < 4; ++q) m[q] = std::min(m[q], line[k + q] - dual[k + q]);
    }
    for (; k < to; ++k) m[0] = std::min(m[0], line[k] - dual[k]);
  };
#endif
  if (skip < 0) {
    range(0, count);
  } else {
    range(0, skip);
    range(skip + 1, count);
  }
#if defined(__SSE2__)
  double lowest[2];
  _mm_storeu_pd(lowest, _mm_min_pd(m0, m1));
  return std::min(lowest[0], lowest[1]);
#else
  return std::min(std::min(m[0], m[1]), std::min(m[2], m[3]));
#endif
}

/// The test's graph as adjacency arrays: node x's arcs at tightAdj[tightStart[x], tightStart[x + 1]). Its
/// arcs are ws.tightFrom -> ws.tightTo, and from the sink to each of ws.sinkTo.
void buildAdjacency(Workspace& ws, std::size_t nodes) {
  const auto sink = static_cast<int>(nodes) - 1;
  ws.tightStart.assign(nodes + 1, 0);
  for (const int f : ws.tightFrom) ++ws.tightStart[static_cast<std::size_t>(f) + 1];
  ws.tightStart[nodes] += static_cast<int>(ws.sinkTo.size());
  for (std::size_t k = 0; k < nodes; ++k) ws.tightStart[k + 1] += ws.tightStart[k];
  ws.tightAdj.resize(ws.tightFrom.size() + ws.sinkTo.size());
  ws.next.assign(ws.tightStart.begin(), ws.tightStart.end() - 1);
  for (std::size_t k = 0; k < ws.tightFrom.size(); ++k) {
    ws.tightAdj[static_cast<std::size_t>(ws.next[static_cast<std::size_t>(ws.tightFrom[k])]++)] = ws.tightTo[k];
  }
  for (const int to : ws.sinkTo) ws.tightAdj[static_cast<std::size_t>(ws.next[static_cast<std::size_t>(sink)]++)] = to;
}

/// Marks in ws.onCycle the nodes of the test's graph that lie on a directed cycle:
/// those of a strongly connected component of more than one node (the graph has no self-loops).
/// Returns whether there is any. Tarjan's algorithm, iterative, on the adjacency arrays buildAdjacency
/// left.
bool markCycles(Workspace& ws, std::size_t nodes) {
  ws.next.assign(ws.tightStart.begin(), ws.tightStart.end() - 1);  // each node's next arc to follow
  ws.onCycle.assign(nodes, 0);
  ws.order.assign(nodes, -1);
  ws.low.assign(nodes, 0);
  ws.state.assign(nodes, 0);  // 1 while on the component stack
  std::vector<int>& call = ws.colsSeen;
  std::vector<int>& stack = ws.component;
  stack.clear();
  int counter = 0;
  bool any = false;
  auto enter = [&](std::size_t x) {
    ws.order[x] = ws.low[x] = counter++;
    stack.push_back(static_cast<int>(x));
    ws.state[x] = 1;
    call.push_back(static_cast<int>(x));
  };
  for (std::size_t root = 0; root < nodes; ++root) {
    if (ws.order[root] >= 0) continue;
    call.clear();
    enter(root);
    while (!call.empty()) {
      const auto x = static_cast<std::size_t>(call.back());
      if (ws.next[x] < ws.tightStart[x + 1]) {
        const auto y = static_cast<std::size_t>(ws.tightAdj[static_cast<std::size_t>(ws.next[x]++)]);
        if (ws.order[y] < 0) {
          enter(y);
        } else if (ws.state[y] != 0) {
          ws.low[x] = std::min(ws.low[x], ws.order[y]);
        }
        continue;
      }
      call.pop_back();
      if (!call.empty()) {
        const auto parent = static_cast<std::size_t>(call.back());
        ws.low[parent] = std::min(ws.low[parent], ws.low[x]);
      }
      if (ws.low[x] != ws.order[x]) continue;
      // x roots a component: the stack from x up
      std::size_t from = stack.size();
      do {
        --from;
      } while (static_cast<std::size_t>(stack[from]) != x);
      const bool cycle = stack.size() - from > 1;
      for (std::size_t k = from; k < stack.size(); ++k) {
        const auto z = static_cast<std::size_t>(stack[k]);
        ws.state[z] = 0;
        if (cycle) ws.onCycle[z] = 1;
      }
      stack.resize(from);
      any = any || cycle;
    }
  }
  return any;
}

/// Whether the test's graph on nodes 0..nodes-1 has a directed cycle; when it has, the adjacency arrays
/// (buildAdjacency) are left for markCycles.
bool hasCycle(Workspace& ws, std::size_t nodes) {
  if (nodes <= 64) {
    // a small graph as bit sets: peel off the nodes no remaining node has an arc into, until none is
    // left (no cycle) or none can go (the rest lies on or behind a cycle)
    std::uint64_t into[64];  // into[x]: the nodes with an arc into x
    std::fill(into, into + nodes, std::uint64_t{0});
    for (std::size_t k = 0; k < ws.tightFrom.size(); ++k) {
      into[static_cast<std::size_t>(ws.tightTo[k])] |= std::uint64_t{1} << ws.tightFrom[k];
    }
    const std::uint64_t fromSink = std::uint64_t{1} << (nodes - 1);
    for (const int to : ws.sinkTo) into[static_cast<std::size_t>(to)] |= fromSink;
    std::uint64_t left = nodes == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << nodes) - 1;
    for (;;) {
      std::uint64_t sources = 0;
      for (std::uint64_t rest = left; rest != 0; rest &= rest - 1) {
        const auto x = static_cast<std::size_t>(std::countr_zero(rest));
        if ((into[x] & left) == 0) sources |= std::uint64_t{1} << x;
      }
      if (sources == 0) break;
      left &= ~sources;
    }
    if (left == 0) return false;
    buildAdjacency(ws, nodes);  // markCycles reads it
    return true;
  }
  buildAdjacency(ws, nodes);
  // iterative depth-first search: a node met again while still on the stack closes a cycle
  ws.state.assign(nodes, 0);  // 0 unseen, 1 on the stack, 2 done
  ws.next.assign(ws.tightStart.begin(), ws.tightStart.end() - 1);
  std::vector<int>& stack = ws.colsSeen;
  for (std::size_t root = 0; root < nodes; ++root) {
    if (ws.state[root] != 0) continue;
    stack.clear();
    stack.push_back(static_cast<int>(root));
    ws.state[root] = 1;
    while (!stack.empty()) {
      const auto x = static_cast<std::size_t>(stack.back());
      if (ws.next[x] == ws.tightStart[x + 1]) {
        ws.state[x] = 2;
        stack.pop_back();
        continue;
      }
      const auto y = static_cast<std::size_t>(ws.tightAdj[static_cast<std::size_t>(ws.next[x]++)]);
      if (ws.state[y] == 1) return true;
      if (ws.state[y] == 0) {
        ws.state[y] = 1;
        stack.push_back(static_cast<int>(y));
      }
    }
  }
  return false;
}

/// Calls visit(c, line[c] - ur - v[c]) for every column of a row whose reduced cost (that difference, in
/// that order) is at or below tol, in ascending order, and stops with false as soon as visit returns
/// false. Nearly every pair is above tol, so SSE2 tests four, then two, at a time and only the pairs at
/// or below it are looked at one by one.
template <typename Visit>
bool forEachPairWithin(const double* line, const double* v, double ur, int cols, double tol, Visit&& visit) {
  int c = 0;
#if defined(__SSE2__)
  const __m128d u2 = _mm_set1_pd(ur);
  const __m128d tol2 = _mm_set1_pd(tol);
  auto within = [&](int at) {
    return _mm_movemask_pd(_mm_cmple_pd(_mm_sub_pd(_mm_sub_pd(_mm_loadu_pd(line + at), u2), _mm_loadu_pd(v + at)), tol2));
  };
  auto visitAll = [&](int from, int bits) {
    for (; bits != 0; bits &= bits - 1) {
      const int k = from + std::countr_zero(static_cast<unsigned>(bits));
      if (!visit(k, line[k] - ur - v[k])) return false;
    }
    return true;
  };
  for (; c + 4 <= cols; c += 4) {
    if (!visitAll(c, within(c) | (within(c + 2) << 2))) return false;
  }
  if (c + 2 <= cols) {
    if (!visitAll(c, within(c))) return false;
    c += 2;
  }
#endif
  for (; c < cols; ++c) {
    const double reduced = line[c] - ur - v[c];
    if (reduced <= tol && !visit(c, reduced)) return false;
  }
  return true;
}

/// provablyUnique() for a row-major matrix of at most 63 rows, as bit sets and without lists: true when
/// the optimum is provably unique. False means only "not shown here" (a cycle, a pair below -tol, an own
/// pair that is not tight): provablyUnique() then decides, and builds what the tie rule needs.
bool provablyUniqueSmall(Workspace& ws, const Matrix<false>& a, int rows, int cols, double tol) {
  ws.onCycleValid = false;  // this test marks no cycles
  const int sink = rows;
  const int nodes = rows + 1;
  const int* rowCol = ws.rowCol.data();
  const int* colRow = ws.colRow.data();
  const double* u = ws.u.data();
  const double* v = ws.v.data();
  std::uint64_t into[64];  // into[x]: the nodes with a tight arc into x
  std::uint64_t out[64];   // out[x]: the nodes x has a tight arc into
  std::fill(into, into + nodes, std::uint64_t{0});
  std::fill(out, out + nodes, std::uint64_t{0});
  bool sinkReached = false;
  auto arc = [&](int from, int to) {
    into[to] |= std::uint64_t{1} << from;
    out[from] |= std::uint64_t{1} << to;
  };
  for (int r = 0; r < rows; ++r) {
    const double* line = a.data + static_cast<std::size_t>(r) * a.stride;
    const double ur = u[r];
    const int own = rowCol[r];
    const bool judged = forEachPairWithin(line, v, ur, cols, tol, [&](int c, double reduced) {
      if (c == own) return true;
      if (reduced < -tol) return false;
      const int to = colRow[c] < 0 ? sink : colRow[c];
      sinkReached = sinkReached || to == sink;
      arc(r, to);
      return true;
    });
    if (!judged) return false;
    if (!(std::abs(line[own] - ur - v[own]) <= tol)) return false;
  }
  if (sinkReached) {
    for (int c = 0; c < cols; ++c) {
      if (colRow[c] >= 0 && std::abs(v[c]) <= tol) arc(sink, colRow[c]);
    }
  }
  // Kahn's order: take the nodes without an arc in, drop their arcs, and so on; every node taken means
  // no cycle
  std::uint64_t ready = 0;
  for (int x = 0; x < nodes; ++x) {
    if (into[x] == 0) ready |= std::uint64_t{1} << x;
  }
  int taken = 0;
  while (ready != 0) {
    const int x = std::countr_zero(ready);
    ready &= ready - 1;
    ++taken;
    for (std::uint64_t next = out[x]; next != 0; next &= next - 1) {
      const int y = std::countr_zero(next);
      into[y] &= ~(std::uint64_t{1} << x);
      if (into[y] == 0) ready |= std::uint64_t{1} << y;
    }
  }
  return taken == nodes;
}

/// Whether the row-by-row optimum is the only one within the tie tolerance, so the tie rule has nothing
/// to choose. Another assignment of the same size and cost differs from this one by cycles of the
/// residual network whose arcs are all tight (reduced cost within tol), so the optimum is unique when
/// the tight residual graph has no cycle. Contracted on the rows (each matched column leads back to its
/// row) plus the sink T: row -> row' for a tight unmatched pair whose column row' holds, row -> T for
/// one whose column is free (a free column is tight to T), T -> the row of a matched column tight to T.
/// Every row is matched, so the source has no residual arc out and lies on no cycle. False, too, when
/// the duals are not within tol of feasible (the canonical step then recomputes them), and when the
/// tight arcs are many (see below).
///
/// Reduced costs are a - u - v with the duals as the search left them, read in memory order;
/// columnShift, when given, is what was folded into v (the column's true dual is v + columnShift).
/// While the tight arcs are few, the whole graph is built and ws.onCycle marks the nodes that lie on a
/// tight cycle (ws.onCycleValid): only their tasks can change under the tie rule. With many ties the
/// scan stops early and answers false without a proof: the tie rule is exact either way.
template <bool kColumnMajor>
bool provablyUnique(Workspace& ws, const Matrix<kColumnMajor>& a, int rows, int cols, double tol,
                    const double* columnShift) {
  const int sink = rows;
  const auto nodes = static_cast<std::size_t>(rows) + 1;
  const int* rowCol = ws.rowCol.data();
  const int* colRow = ws.colRow.data();
  const double* u = ws.u.data();
  const double* v = ws.v.data();
  ws.onCycleValid = false;
  ws.tightFrom.clear();
  ws.tightTo.clear();
  ws.tightCol.clear();
  ws.sinkTo.clear();
  // The sink's arcs go to the row of every matched column tight to T (true dual v = 0). They can close
  // a cycle only once the sink has an arc in (a row's tight pair to a free column), so they are found
  // then, and never when every column is matched.
  bool sinkReached = false;
  auto reachSink = [&]() {
    sinkReached = true;
    for (int c = 0; c < cols; ++c) {
      const double trueV = columnShift != nullptr ? v[c] + columnShift[c] : v[c];
      if (colRow[c] >= 0 && std::abs(trueV) <= tol) ws.sinkTo.push_back(colRow[c]);
    }
  };
  // the whole graph is built while the rows' arcs stay this few; past it, ties are many and most tasks
  // lie on a cycle anyway
  const std::size_t wholeGraphArcs = 4 * nodes + 64;
  auto pair = [&](int r, int c, double reduced) {
    if (rowCol[r] == c) return std::abs(reduced) <= tol;
    if (reduced <= tol) {
      if (reduced < -tol) return false;
      ws.tightFrom.push_back(r);
      ws.tightTo.push_back(colRow[c] < 0 ? sink : colRow[c]);
      ws.tightCol.push_back(c);
      if (colRow[c] < 0 && !sinkReached) reachSink();
    }
    return true;
  };
  // after `done` of `lines` lines: false once the arcs so far, projected over every line, pass the
  // budget. So many ties make a unique optimum unlikely, and proving either answer would cost more
  // than the tie rule, which is exact whether or not the optimum is unique: it decides then.
  auto fewArcsSoFar = [&](int done, int lines) {
    return ws.tightFrom.size() * static_cast<std::size_t>(lines) <= wholeGraphArcs * static_cast<std::size_t>(done);
  };
  // A column read column-major is settled by the smallest reduced cost over its other pairs, taken
  // without branches, when that is above tol, and read again pair by pair only when not; a row-major
  // row is read once, two pairs at a time (forEachPairWithin).
  if (kColumnMajor) {
    for (int c = 0; c < cols; ++c) {
      const double* column = a.data + static_cast<std::size_t>(c) * a.stride;
      const int own = colRow[c];
      if (own < 0 ? lowestExcept(column, u, rows, -1) - v[c] > tol
                  : lowestExcept(column, u, rows, own) - v[c] > tol && std::abs(column[own] - u[own] - v[c]) <= tol) {
        continue;
      }
      for (int r = 0; r < rows; ++r) {
        if (!pair(r, c, column[r] - u[r] - v[c])) return false;
      }
      if (!fewArcsSoFar(c + 1, cols)) return false;
    }
  } else {
    for (int r = 0; r < rows; ++r) {
      const double* line = a.data + static_cast<std::size_t>(r) * a.stride;
      const double ur = u[r];
      if (!forEachPairWithin(line, v, ur, cols, tol, [&](int c, double reduced) { return pair(r, c, reduced); })) {
        return false;
      }
      // the row's own pair: above tol it was not looked at, and is not tight either
      const int own = rowCol[r];
      if (!(line[own] - ur - v[own] <= tol)) return false;
      if (!fewArcsSoFar(r + 1, rows)) return false;
    }
  }
  if (ws.tightFrom.empty()) return true;
  // the cycle search (bit sets up to 64 nodes, else depth-first) is the cheaper test; only a graph with a
  // cycle is worth Tarjan's marks
  if (!hasCycle(ws, nodes)) return true;
  ws.onCycleValid = true;
  return !markCycles(ws, nodes);
}

/// The dense copy of a workers x tasks problem in its own orientation: out = c + g for a capable pair,
/// the penalty for an incapable one, chosen without a branch (the flags are scattered, so a branch
/// mispredicts on a good share of the pairs); the values are copied bit for bit. Returns max(1, the
/// largest capable c + g), the tie tolerance's scale.
double copyWithPenalty(double* out, const double* c, const unsigned char* capable, const double* g,
                       std::size_t workers, std::size_t tasks, double penalty) {
  double largest = 1;
#if defined(__SSE2__)
  const __m128d penalty2 = _mm_set1_pd(penalty);
  __m128d top = _mm_set1_pd(1.0);
#endif
  for (std::size_t i = 0; i < workers; ++i) {
    const std::size_t row = i * tasks;
    const double gi = g[i];
    std::size_t j = 0;
#if defined(__SSE2__)
    const __m128d g2 = _mm_set1_pd(gi);
    const __m128i zero = _mm_setzero_si128();
    for (; j + 4 <= tasks; j += 4) {
      const std::size_t k = row + j;
      // four flags, each byte spread over a 64-bit lane: all ones where the pair is incapable
      std::int32_t flags;
      std::memcpy(&flags, capable + k, sizeof flags);
      __m128i spread = _mm_cvtsi32_si128(flags);
      spread = _mm_unpacklo_epi8(spread, spread);
      spread = _mm_unpacklo_epi16(spread, spread);
      const __m128d off0 = _mm_castsi128_pd(_mm_cmpeq_epi8(_mm_unpacklo_epi32(spread, spread), zero));
      const __m128d off1 = _mm_castsi128_pd(_mm_cmpeq_epi8(_mm_unpackhi_epi32(spread, spread), zero));
      const __m128d value0 = _mm_andnot_pd(off0, _mm_add_pd(_mm_loadu_pd(c + k), g2));
      const __m128d value1 = _mm_andnot_pd(off1, _mm_add_pd(_mm_loadu_pd(c + k + 2), g2));
      _mm_storeu_pd(out + k, _mm_or_pd(value0, _mm_and_pd(off0, penalty2)));
      _mm_storeu_pd(out + k + 2, _mm_or_pd(value1, _mm_and_pd(off1, penalty2)));
      top = _mm_max_pd(top, _mm_max_pd(value0, value1));  // an incapable lane reads +0
    }
    if (j + 2 <= tasks) {
      const std::size_t k = row + j;
      const __m128d on = _mm_castsi128_pd(_mm_set_epi64x(-static_cast<long long>(capable[k + 1] != 0),
                                                         -static_cast<long long>(capable[k] != 0)));
      const __m128d value = _mm_and_pd(on, _mm_add_pd(_mm_loadu_pd(c + k), g2));
      _mm_storeu_pd(out + k, _mm_or_pd(value, _mm_andnot_pd(on, penalty2)));
      top = _mm_max_pd(top, value);
      j += 2;
    }
#endif
    for (; j < tasks; ++j) {
      const std::size_t k = row + j;
      const double value = capable[k] != 0 ? c[k] + gi : penalty;
      if (value < penalty) largest = std::max(largest, value);
      out[k] = value;
    }
  }
#if defined(__SSE2__)
  double pair[2];
  _mm_storeu_pd(pair, top);
  largest = std::max(largest, std::max(pair[0], pair[1]));
#endif
  return largest;
}

/// The dense copy of a workers x tasks problem whose pairs are all capable, tasks the rows:
/// out[j * workers + i] = c_ij + g_i. In square tiles, so that the reads and the writes each stay within
/// a few cache lines at a time. Returns max(1, the largest c + g), the tie tolerance's scale.
double copyTransposed(double* out, const double* c, const double* g, std::size_t workers, std::size_t tasks) {
  constexpr std::size_t kTile = 8;
  double largest = 1;
  for (std::size_t i0 = 0; i0 < workers; i0 += kTile) {
    const std::size_t i1 = std::min(workers, i0 + kTile);
    for (std::size_t j0 = 0; j0 < tasks; j0 += kTile) {
      const std::size_t j1 = std::min(tasks, j0 + kTile);
      for (std::size_t i = i0; i < i1; ++i) {
        const double gi = g[i];
        const double* row = c + i * tasks;
        for (std::size_t j = j0; j < j1; ++j) {
          const double value = row[j] + gi;
          out[j * workers + i] = value;
          largest = std::max(largest, value);
        }
      }
    }
  }
  return largest;
}

/// provablyUnique() for a row-major matrix: the bit-set test first where it applies (at most 63 rows),
/// the full test when it cannot show uniqueness.
bool provablyUniqueRows(Workspace& ws, const Matrix<false>& a, int rows, int cols, double tol) {
  return (rows < 64 && provablyUniqueSmall(ws, a, rows, cols, tol)) || provablyUnique(ws, a, rows, cols, tol, nullptr);
}

/// The general case: min-cost maximum matching of a dense n x m matrix (n <= m), +inf marking forbidden pairs.
///
/// Successive shortest paths in S -> row -> col -> T: each round one multi-source Dijkstra from
/// every free row at once (reduced costs with node potentials keep every arc >= 0), augmenting
/// along the globally shortest path to any free column. Every intermediate matching is then a
/// min-cost matching of its size, and the last one (no augmenting path left, or every row
/// matched) is min-cost among the maximum matchings.
///
/// Invariants: free rows keep potential 0 = pi(S), free columns keep potential pi(T), so a
/// Dijkstra can start every free row at distance 0 and stop at the first free column it settles.
class DenseLsap {
 public:
  DenseLsap(int rows, int cols, const double* cost) : n_(rows), m_(cols), a_(cost) {
    const auto n = static_cast<std::size_t>(n_);
    const auto m = static_cast<std::size_t>(m_);
    rowCol_.assign(n, -1);
    colRow_.assign(m, -1);
    rowPi_.assign(n, 0.0);
    colPi_.assign(m, 0.0);
    dist_.assign(m, kInf);
    pred_.assign(m, -1);
    remaining_.assign(m, 0);
    settled_.reserve(m);
    freeMin_.assign(m, kInf);
    freeArg_.assign(m, -1);
    // the best free row per column: free rows have potential 0, so it seeds each Dijkstra
    for (int c = 0; c < m_; ++c) refreshFreeMin(c);
  }

  void solve() {
    for (int round = 0; round < n_; ++round) {
      if (!augment()) break;
    }
  }

  const std::vector<int>& rowCol() const { return rowCol_; }
  const std::vector<double>& rowPi() const { return rowPi_; }
  const std::vector<double>& colPi() const { return colPi_; }
  double sinkPi() const { return sinkPi_; }

 private:
  double at(int r, int c) const {
    return a_[static_cast<std::size_t>(r) * static_cast<std::size_t>(m_) + static_cast<std::size_t>(c)];
  }

  void refreshFreeMin(int c) {
    double best = kInf;
    int arg = -1;
    for (int r = 0; r < n_; ++r) {
      if (rowCol_[static_cast<std::size_t>(r)] >= 0) continue;
      const double v = at(r, c);
      if (v < best) {
        best = v;
        arg = r;
      }
    }
    freeMin_[static_cast<std::size_t>(c)] = best;
    freeArg_[static_cast<std::size_t>(c)] = arg;
  }

  // one Dijkstra + augmentation; false when no free column is reachable
  bool augment() {
    // unsettled columns live in remaining_[0, left), so each step scans only those
    int left = m_;
    settled_.clear();
    int sink = -1;
    // seed: every free row at distance 0, and free rows have potential 0
    double best = kInf;
    int bestAt = -1;
    for (int c = 0; c < m_; ++c) {
      const auto ck = static_cast<std::size_t>(c);
      remaining_[ck] = c;
      const double d = freeMin_[ck] - colPi_[ck];
      dist_[ck] = d;
      pred_[ck] = freeArg_[ck];
      if (d < best || (d == best && colRow_[ck] < 0)) {
        best = d;
        bestAt = c;
      }
    }
    for (;;) {
      if (bestAt < 0 || best == kInf) return false;
      const int next = remaining_[static_cast<std::size_t>(bestAt)];
      remaining_[static_cast<std::size_t>(bestAt)] = remaining_[static_cast<std::size_t>(--left)];
      settled_.push_back(next);
      const int row = colRow_[static_cast<std::size_t>(next)];
      if (row < 0) {
        sink = next;
        break;
      }
      // the matched arc back to the row is tight, so the row sits at the same distance; relax
      // the unsettled columns from it and pick the closest in the same pass
      const double base = best + rowPi_[static_cast<std::size_t>(row)];
      const double* costs = a_ + static_cast<std::size_t>(row) * static_cast<std::size_t>(m_);
      best = kInf;
      bestAt = -1;
      for (int k = 0; k < left; ++k) {
        const int c = remaining_[static_cast<std::size_t>(k)];
        const auto ck = static_cast<std::size_t>(c);
        double d = dist_[ck];
        const double through = base + costs[c] - colPi_[ck];
        if (through < d) {
          d = through;
          dist_[ck] = d;
          pred_[ck] = row;
        }
        // a free column wins ties: it ends the search
        if (d < best || (d == best && colRow_[ck] < 0)) {
          best = d;
          bestAt = k;
        }
      }
    }

    // potentials += min(distance, distance to T); unsettled nodes all get the sink distance
    const double toSink = dist_[static_cast<std::size_t>(sink)];
    for (int r = 0; r < n_; ++r) {
      if (rowCol_[static_cast<std::size_t>(r)] >= 0) rowPi_[static_cast<std::size_t>(r)] += toSink;
    }
    for (int c = 0; c < m_; ++c) colPi_[static_cast<std::size_t>(c)] += toSink;
    for (const int c : settled_) {
      const double back = toSink - dist_[static_cast<std::size_t>(c)];
      colPi_[static_cast<std::size_t>(c)] -= back;
      const int r = colRow_[static_cast<std::size_t>(c)];
      if (r >= 0) rowPi_[static_cast<std::size_t>(r)] -= back;
    }
    sinkPi_ += toSink;

    // flip the path; its first row leaves the free set
    int c = sink;
    int origin = -1;
    for (;;) {
      const int r = pred_[static_cast<std::size_t>(c)];
      const int previous = rowCol_[static_cast<std::size_t>(r)];
      rowCol_[static_cast<std::size_t>(r)] = c;
      colRow_[static_cast<std::size_t>(c)] = r;
      if (previous < 0) {
        origin = r;
        break;
      }
      c = previous;
    }
    for (int col = 0; col < m_; ++col) {
      if (freeArg_[static_cast<std::size_t>(col)] == origin) refreshFreeMin(col);
    }
    return true;
  }

  int n_;
  int m_;
  const double* a_;  // row-major n x m, +inf = forbidden
  std::vector<int> rowCol_;
  std::vector<int> colRow_;
  std::vector<double> rowPi_;
  std::vector<double> colPi_;
  double sinkPi_ = 0;
  std::vector<double> dist_;
  std::vector<int> pred_;
  std::vector<int> remaining_;
  std::vector<int> settled_;
  std::vector<double> freeMin_;  // per column, min cost over free rows
  std::vector<int> freeArg_;     // and the row giving it
};

/// The shape of one solve: the smaller side of the problem becomes the search's rows.
struct Orientation {
  int n;           // workers
  int l;           // tasks
  bool transpose;  // tasks are the rows
  int rows;
  int cols;
  std::size_t pairs;
  bool allCapable;
  double tol;  // the uniqueness test's tie tolerance
};

/// What the row-by-row search found: whether it matched every row, and whether that answer is
/// provably the only optimum (then the tie rule has nothing to do).
struct SearchOutcome {
  bool solved = false;
  bool unique = false;
};

// Every pair capable: the search reads the problem's matrix as it is. Workers the rows (every worker is
// matched), g_i is a row constant folded into u; tasks the rows, read down the worker-major matrix, it is
// a column constant folded into v.
template <bool kColumnMajor>
SearchOutcome searchInPlace(Workspace& ws, const Problem& problem, const Orientation& o) {
  const double* g = problem.availabilityData();
  std::vector<double>& dual = kColumnMajor ? ws.v : ws.u;
  const auto lines = static_cast<std::size_t>(kColumnMajor ? o.cols : o.rows);
  SearchOutcome out;
  for (std::size_t i = 0; i < lines; ++i) dual[i] = -g[i];
  const Matrix<kColumnMajor> a{problem.costData(), static_cast<std::size_t>(kColumnMajor ? o.rows : o.cols)};
  out.solved = rowByRow(ws, a, o.rows, o.cols);
  if (out.solved) {
    if constexpr (kColumnMajor) {
      out.unique = provablyUnique(ws, a, o.rows, o.cols, o.tol, g);
    } else {
      out.unique = provablyUniqueRows(ws, a, o.rows, o.cols, o.tol);
    }
  }
  for (std::size_t i = 0; i < lines; ++i) dual[i] += g[i];
  return out;
}

// Fills ws.cost with the dense copy in the search's orientation (c + g, the penalty for an incapable
// pair) and returns max(1, the largest capable c + g).
double copyForSearch(Workspace& ws, const Problem& problem, const Orientation& o, double penalty) {
  ws.cost.resize(o.pairs);
  const double* c = problem.costData();
  const double* g = problem.availabilityData();
  const unsigned char* capable = problem.capableData();
  const auto lu = static_cast<std::size_t>(o.l);
  const auto nu = static_cast<std::size_t>(o.n);
  double largest = 1;
  if (o.transpose && o.allCapable) {
    largest = copyTransposed(ws.cost.data(), c, g, nu, lu);
  } else if (o.transpose) {
    for (std::size_t i = 0; i < nu; ++i) {
      for (std::size_t j = 0; j < lu; ++j) {
        const std::size_t k = i * lu + j;
        const double value = capable[k] != 0 ? c[k] + g[i] : penalty;
        if (value < penalty) largest = std::max(largest, value);
        ws.cost[j * nu + i] = value;
      }
    }
  } else {
    largest = copyWithPenalty(ws.cost.data(), c, capable, g, nu, lu, penalty);
  }
  return largest;
}

// A dense copy in the search's orientation, c + g, and for an incapable pair a finite penalty larger
// than any assignment of capable pairs costs: the searches then never meet +inf (whose scattered
// comparisons cost as much as the search), and an answer that avoids every penalty is the optimum of
// the problem itself. One that needs a penalty means capability limits the cardinality: the general
// method solves that, with +inf back in place.
SearchOutcome searchDenseCopy(Workspace& ws, const Problem& problem, const Orientation& o) {
  const auto ru = static_cast<std::size_t>(o.rows);
  const auto cu = static_cast<std::size_t>(o.cols);
  const double penalty = 2.0 * (static_cast<double>(o.rows) + 1.0) * std::max(1.0, problem.pairCostBound());
  const double largest = copyForSearch(ws, problem, o, penalty);
  SearchOutcome out;
  const Matrix<false> a{ws.cost.data(), cu};
  out.solved = rowByRow(ws, a, o.rows, o.cols);
  ws.largest = largest;
  for (std::size_t r = 0; r < ru && out.solved; ++r) {
    out.solved = ws.cost[r * cu + static_cast<std::size_t>(ws.rowCol[r])] < penalty;
  }
  if (out.solved) {
    out.unique = provablyUniqueRows(ws, a, o.rows, o.cols, o.tol);
  } else {
    std::replace(ws.cost.begin(), ws.cost.end(), penalty, kInf);
  }
  return out;
}

/// Network potentials in the search's orientation: c + rowPi - colPi >= 0, pi(S) = 0, in the thread's
/// buffers, with the matching they belong to.
struct SearchDuals {
  std::vector<int> denseRowCol;  // the general method's answer; the search's stays in the workspace
  double sinkPi = 0;
};

// The potentials of a solved search (only when the tie rule will need them), or else the general
// method's answer and potentials.
SearchDuals dualsOrGeneralMethod(Workspace& ws, AnswerBuffers& answer, const Orientation& o,
                                 const SearchOutcome& search) {
  const auto ru = static_cast<std::size_t>(o.rows);
  const auto cu = static_cast<std::size_t>(o.cols);
  std::vector<double>& rowPi = answer.rowPi;
  std::vector<double>& colPi = answer.colPi;
  SearchDuals duals;
  if (search.solved) {
    if (!search.unique) {
      // every row is matched: shift so that pi(S) = 0 stays below every row's potential
      const double top = *std::max_element(ws.u.begin(), ws.u.end());
      rowPi.resize(ru);
      colPi.resize(cu);
      for (std::size_t r = 0; r < ru; ++r) rowPi[r] = top - ws.u[r];
      for (std::size_t col = 0; col < cu; ++col) colPi[col] = ws.v[col] + top;
      duals.sinkPi = top;
    }
  } else {
    DenseLsap lsap(o.rows, o.cols, ws.cost.data());
    lsap.solve();
    duals.denseRowCol = lsap.rowCol();
    rowPi = lsap.rowPi();
    colPi = lsap.colPi();
    duals.sinkPi = lsap.sinkPi();
  }
  return duals;
}

// The matching read back in the problem's orientation: the worker of each task, -1 when none.
std::vector<int> workersOfTasks(const std::vector<int>& rowCol, const Orientation& o) {
  std::vector<int> workerOfTask(static_cast<std::size_t>(o.l), -1);
  for (std::size_t r = 0; r < static_cast<std::size_t>(o.rows); ++r) {
    const int col = rowCol[r];
    if (col < 0) continue;
    if (o.transpose) {
      workerOfTask[r] = col;
    } else {
      workerOfTask[static_cast<std::size_t>(col)] = static_cast<int>(r);
    }
  }
  return workerOfTask;
}

// The search's potentials in the problem's orientation, workers on the source side.
void orientPotentials(detail::Potentials& potentials, AnswerBuffers& answer, const Orientation& o, double sinkPi) {
  std::vector<double>& rowPi = answer.rowPi;
  std::vector<double>& colPi = answer.colPi;
  if (o.transpose) {
    // reversing every arc of the network negates the potentials and swaps S and T
    potentials.worker.resize(static_cast<std::size_t>(o.n));
    potentials.task.resize(static_cast<std::size_t>(o.l));
    for (std::size_t i = 0; i < static_cast<std::size_t>(o.cols); ++i) potentials.worker[i] = -colPi[i];
    for (std::size_t j = 0; j < static_cast<std::size_t>(o.rows); ++j) potentials.task[j] = -rowPi[j];
    potentials.source = -sinkPi;
    potentials.sink = 0;
  } else {
    potentials.worker.swap(rowPi);
    potentials.task.swap(colPi);
    potentials.source = 0;
    potentials.sink = sinkPi;
  }
}

// What the uniqueness test learnt about the tight graph, handed on so the canonical step need not
// find it again.
void passTightGraph(detail::Potentials& potentials, const Workspace& ws, const Orientation& o,
                    const std::vector<int>& workerOfTask) {
  // a task off every tight cycle keeps its worker under the tie rule: its node is a row of the
  // test's graph (tasks the rows), or folds into its worker's row, or into T when it is free
  potentials.on_cycle.resize(static_cast<std::size_t>(o.l));
  for (std::size_t j = 0; j < static_cast<std::size_t>(o.l); ++j) {
    const int node = o.transpose ? static_cast<int>(j) : workerOfTask[j] >= 0 ? workerOfTask[j] : o.rows;
    potentials.on_cycle[j] = ws.onCycle[static_cast<std::size_t>(node)];
  }
  // and the test saw every tight unmatched pair: the canonical step need not look for them
  const std::size_t rowArcs = ws.tightCol.size();
  potentials.tight_pairs.resize(rowArcs);
  for (std::size_t k = 0; k < rowArcs; ++k) {
    const int r = ws.tightFrom[k], col = ws.tightCol[k];
    potentials.tight_pairs[k] = o.transpose ? std::make_pair(col, r) : std::make_pair(r, col);
  }
  potentials.tight_pairs_complete = true;
}

// An answer not shown unique goes through the tie rule, with the potentials that prove it optimal.
void applyTieRule(const Problem& problem, const Workspace& ws, AnswerBuffers& answer, const Orientation& o, bool solved,
                  double sinkPi, std::vector<int>& workerOfTask) {
  detail::Potentials& potentials = answer.potentials;
  potentials.on_cycle.clear();
  potentials.tight_pairs.clear();
  potentials.tight_pairs_complete = false;
  orientPotentials(potentials, answer, o, sinkPi);
  // the duals of either search satisfy every reduced cost >= 0 by construction
  potentials.exact = true;
  // the tie tolerance's scale: read in the copy when one was made, else here, only now that it is needed
  potentials.largest = solved && ws.largest == 0 ? detail::largestPairCost(problem, o.allCapable) : ws.largest;
  if (solved && ws.onCycleValid) passTightGraph(potentials, ws, o, workerOfTask);
  detail::canonicalise(problem, workerOfTask, &potentials);
}

}  // namespace

Solution LsapSolver::solve(const Problem& problem) const {
  if (!problem.budgets().empty()) {
    throw std::invalid_argument("LsapSolver: the problem has " + std::to_string(problem.budgets().size()) +
                                " budget constraint(s); budgets need the MILP solver (glpk), lsap handles only "
                                "problems without budgets");
  }
  Orientation o{};
  o.n = problem.workers();
  o.l = problem.tasks();
  // the smaller side becomes the rows
  o.transpose = o.n > o.l;
  o.rows = o.transpose ? o.l : o.n;
  o.cols = o.transpose ? o.n : o.l;
  if (o.rows == 0) return detail::makeSolution(problem, std::vector<int>(static_cast<std::size_t>(o.l), -1));

  Workspace& ws = workspace();
  ws.reset(o.rows, o.cols);
  ws.largest = 0;  // known where a copy reads every pair; else found only when the tie rule needs it
  o.pairs = static_cast<std::size_t>(o.n) * static_cast<std::size_t>(o.l);
  o.allCapable = std::memchr(problem.capableData(), 0, o.pairs) == nullptr;
  // at least canonical.cpp's tolerance, so the uniqueness test never skips a tie it would see
  o.tol = kRelativeTolerance * std::max(1.0, problem.pairCostBound());

  SearchOutcome search;
  if (o.allCapable && !o.transpose) {
    search = searchInPlace<false>(ws, problem, o);
  } else if (o.allCapable && o.pairs <= kStridedLimit) {
    search = searchInPlace<true>(ws, problem, o);
  } else {
    search = searchDenseCopy(ws, problem, o);
  }

  AnswerBuffers& answer = answerBuffers();
  const SearchDuals duals = dualsOrGeneralMethod(ws, answer, o, search);
  std::vector<int> workerOfTask = workersOfTasks(search.solved ? ws.rowCol : duals.denseRowCol, o);
  if (!search.unique) applyTieRule(problem, ws, answer, o, search.solved, duals.sinkPi, workerOfTask);
  return detail::makeSolution(problem, std::move(workerOfTask));
}

}  // namespace workcell::alloc
