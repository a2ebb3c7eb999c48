#pragma once

#include <string>
#include <vector>

namespace workcell::cli {

/// The processes of an `mpirun -np N workcell ...` (one when workcell runs alone, or was built without
/// MPI). MPI is started only when the process was launched by mpirun, so a plain run never pays for it.
class MpiWorld {
 public:
  /// The world of this process, started on first use.
  static const MpiWorld& get();
  ~MpiWorld();
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Waits until every rank got here (nothing without MPI).
  void barrier() const;
  /// Every rank's text, on rank 0 in rank order (rank 0's own first); other ranks get an empty list.
  std::vector<std::string> gatherToRoot(const std::string& text) const;
  /// Ends every rank with this exit code (MPI_Abort): one rank's error must not leave the others waiting
  /// in a collective. Does nothing without MPI.
  void abortAll(int code) const;

 private:
  MpiWorld();
  int rank_ = 0;
  int size_ = 1;
  bool started_ = false;
};

}  // namespace workcell::cli
