#include "workcell/alloc/solver.hpp"

namespace workcell::alloc {

std::string_view toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOptimal:
      return "optimal";
    case SolveStatus::kPartial:
      return "partial";
    case SolveStatus::kInfeasible:
      return "infeasible";
  }
  return "unknown";
}

std::optional<SolverChoice> parseSolverChoice(std::string_view text) {
  if (text == "auto") return SolverChoice::kAuto;
  if (text == "glpk") return SolverChoice::kGlpk;
  if (text == "lsap") return SolverChoice::kLsap;
  return std::nullopt;
}

std::string_view toString(SolverChoice choice) {
  switch (choice) {
    case SolverChoice::kAuto:
      return "auto";
    case SolverChoice::kGlpk:
      return "glpk";
    case SolverChoice::kLsap:
      return "lsap";
  }
  return "unknown";
}

SolverChoice resolveSolverChoice(SolverChoice choice, const Problem& problem) {
  if (choice != SolverChoice::kAuto) return choice;
  return problem.budgets().empty() ? SolverChoice::kLsap : SolverChoice::kGlpk;
}

Solution solveWith(SolverChoice choice, const Problem& problem) {
  // an explicit lsap request with budgets reaches LsapSolver, which refuses it
  if (resolveSolverChoice(choice, problem) == SolverChoice::kLsap) return LsapSolver().solve(problem);
  return GlpkSolver().solve(problem);
}

}  // namespace workcell::alloc
