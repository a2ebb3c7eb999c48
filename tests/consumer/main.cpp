// Runs a two-task job nominally through an installed workcell and checks its makespan (4 s + 6 s).
#include <cstdio>
#include "workcell/episode/run.hpp"
#include "workcell/version.hpp"
int main() {
  const auto job = workcell::job::parseJob(
      "job: one\nworkers: [{name: r, kind: robot}]\n"
      "tasks: [{name: x, duration: {r: 4}}, {name: y, duration: {r: 6}}]\ngroups: [[x, y]]\n", "inline.yaml");
  const auto result = workcell::episode::run({.job = &job, .executor = "nominal"});
  std::printf("workcell %s: makespan %g s (expected 10)\n", workcell::kVersion, result.makespan);
  return result.success && result.makespan == 10 ? 0 : 1;
}
