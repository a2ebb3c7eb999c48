#include <glpk.h>

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "canonical.hpp"
#include "workcell/alloc/solver.hpp"

#include "glpk_support.hpp"

namespace workcell::alloc {

namespace {


std::string budgetLabel(const Problem& problem, std::size_t k) {
  const Budget& b = problem.budgets()[k];
  return b.name.empty() ? "budget " + std::to_string(k) : "budget '" + b.name + "'";
}

/// Builds the docs/method.md section 4 MILP with the given budget rows and solves it; true when
/// feasible, with the assignment in workerOfTask.
bool solveMilp(const Problem& problem, int cardinality, const std::vector<std::size_t>& budgetRows,
               std::vector<int>& workerOfTask) {
  const int n = problem.workers();
  const int l = problem.tasks();
  const TerminalSilencer silencer;
  GlpProb lp(glp_create_prob());
  glp_prob* p = lp.get();
  glp_set_obj_dir(p, GLP_MIN);

  // rows: one per task (<= 1), one per worker (<= 1), cardinality (= K), one per budget (<= T_k)
  const int taskRow0 = 1;
  const int workerRow0 = taskRow0 + l;
  const int cardinalityRow = workerRow0 + n;
  const int budgetRow0 = cardinalityRow + 1;
  const int rowCount = cardinalityRow + static_cast<int>(budgetRows.size());
  glp_add_rows(p, rowCount);
  for (int j = 0; j < l; ++j) glp_set_row_bnds(p, taskRow0 + j, GLP_UP, 0.0, 1.0);
  for (int i = 0; i < n; ++i) glp_set_row_bnds(p, workerRow0 + i, GLP_UP, 0.0, 1.0);
  glp_set_row_bnds(p, cardinalityRow, GLP_FX, cardinality, cardinality);
  for (std::size_t b = 0; b < budgetRows.size(); ++b) {
    const double limit = problem.budgets()[budgetRows[b]].limit;
    glp_set_row_bnds(p, budgetRow0 + static_cast<int>(b), GLP_UP, 0.0, limit);
  }

  // columns: binary x_ij for every pair, fixed to 0 when the worker is not capable
  const int columnCount = n * l;
  glp_add_cols(p, columnCount);
  std::vector<int> ia(1, 0);
  std::vector<int> ja(1, 0);
  std::vector<double> ar(1, 0.0);
  const std::size_t estimate = 1 + static_cast<std::size_t>(columnCount) * (3 + budgetRows.size());
  ia.reserve(estimate);
  ja.reserve(estimate);
  ar.reserve(estimate);
  auto put = [&](int row, int col, double value) {
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(value);
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < l; ++j) {
      const int col = 1 + i * l + j;
      glp_set_col_kind(p, col, GLP_BV);
      if (!problem.capable(i, j)) glp_set_col_bnds(p, col, GLP_FX, 0.0, 0.0);
      glp_set_obj_coef(p, col, problem.pairCost(i, j));
      put(taskRow0 + j, col, 1.0);
      put(workerRow0 + i, col, 1.0);
      put(cardinalityRow, col, 1.0);
      const auto pairIndex = static_cast<std::size_t>(i) * static_cast<std::size_t>(l) + static_cast<std::size_t>(j);
      for (std::size_t b = 0; b < budgetRows.size(); ++b) {
        const auto& usage = problem.budgets()[budgetRows[b]].usage;
        if (!usage.empty() && usage[pairIndex] != 0.0) put(budgetRow0 + static_cast<int>(b), col, usage[pairIndex]);
      }
    }
  }
  glp_load_matrix(p, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());

  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  const int ret = glp_intopt(p, &parm);
  if (ret == GLP_ENOPFS) return false;  // the presolver found the lp relaxation infeasible
  if (ret != 0) throw std::runtime_error("GlpkSolver: glp_intopt failed with code " + std::to_string(ret));
  const int status = glp_mip_status(p);
  if (status == GLP_NOFEAS) return false;
  if (status != GLP_OPT && status != GLP_FEAS) {
    throw std::runtime_error("GlpkSolver: glp_intopt ended with mip status " + std::to_string(status));
  }
  workerOfTask.assign(static_cast<std::size_t>(l), -1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < l; ++j) {
      if (glp_mip_col_val(p, 1 + i * l + j) > 0.5) workerOfTask[static_cast<std::size_t>(j)] = i;
    }
  }
  return true;
}

// why the budgets fail: the ones that fail alone, or else all of them together
std::string explainInfeasible(const Problem& problem, int cardinality) {
  const std::size_t count = problem.budgets().size();
  const std::string what = "no assignment of " + std::to_string(cardinality) + " task(s)";
  if (count == 1) return "budgets are infeasible: " + budgetLabel(problem, 0) + " admits " + what;
  std::vector<std::size_t> alone;
  std::vector<int> scratch;
  for (std::size_t k = 0; k < count; ++k) {
    const bool feasible = cardinality == 0 ? problem.budgets()[k].limit >= 0
                                           : solveMilp(problem, cardinality, {k}, scratch);
    if (!feasible) alone.push_back(k);
  }
  std::string names;
  const std::size_t listed = alone.empty() ? count : alone.size();
  for (std::size_t k = 0; k < listed; ++k) {
    if (k > 0) names += ", ";
    names += budgetLabel(problem, alone.empty() ? k : alone[k]);
  }
  if (alone.empty()) return "budgets are infeasible: " + names + " are jointly infeasible (" + what + " satisfies all)";
  return "budgets are infeasible: " + names + (alone.size() == 1 ? " admits " : " each admit ") + what;
}

}  // namespace

Solution GlpkSolver::solve(const Problem& problem) const {
  const int cardinality = detail::maxMatchingSize(problem);
  const bool withBudgets = !problem.budgets().empty();
  std::vector<int> workerOfTask(static_cast<std::size_t>(problem.tasks()), -1);

  bool feasible = true;
  if (cardinality == 0) {
    // the empty assignment is the only one; it uses 0 of every budget
    for (const Budget& b : problem.budgets()) feasible = feasible && b.limit >= 0;
  } else {
    std::vector<std::size_t> rows(problem.budgets().size());
    for (std::size_t k = 0; k < rows.size(); ++k) rows[k] = k;
    feasible = solveMilp(problem, cardinality, rows, workerOfTask);
    if (!feasible && !withBudgets) {
      throw std::runtime_error("GlpkSolver: GLPK found no assignment of " + std::to_string(cardinality) +
                               " tasks although a matching of that size exists");
    }
  }
  if (!feasible) return detail::makeInfeasibleSolution(problem, explainInfeasible(problem, cardinality));
  if (!withBudgets) detail::canonicalise(problem, workerOfTask);
  return detail::makeSolution(problem, std::move(workerOfTask));
}

}  // namespace workcell::alloc
