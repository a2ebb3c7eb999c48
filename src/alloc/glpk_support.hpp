// What both GLPK users of alloc need: an owning pointer to a problem and a silenced terminal.
#pragma once

#include <glpk.h>

#include <memory>

namespace workcell::alloc {

struct GlpProbDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};
using GlpProb = std::unique_ptr<glp_prob, GlpProbDeleter>;

/// Frees this thread's GLPK environment when the thread ends. GLPK 5.0 makes one per thread on first use
/// and never frees it, so every thread of a sweep that solved a MILP would leak it; call before a solve.
inline void releaseEnvironmentAtThreadExit() {
  struct Releaser {
    ~Releaser() { glp_free_env(); }
  };
  thread_local Releaser releaser;
  (void)releaser;
}

/// Silences GLPK's terminal output for a solve and puts back what it was. The setting lives in GLPK's
/// environment, which Debian's GLPK 5.0 keeps per thread, so solves on other threads are not affected;
/// the environment is freed when the thread ends.
class TerminalSilencer {
 public:
  TerminalSilencer() : previous_((releaseEnvironmentAtThreadExit(), glp_term_out(GLP_OFF))) {}
  ~TerminalSilencer() { glp_term_out(previous_); }
  TerminalSilencer(const TerminalSilencer&) = delete;
  TerminalSilencer& operator=(const TerminalSilencer&) = delete;

 private:
  int previous_;
};

}  // namespace workcell::alloc
