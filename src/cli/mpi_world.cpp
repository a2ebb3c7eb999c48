#include "mpi_world.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef WORKCELL_HAS_MPI
// the C API only: Open MPI's deprecated C++ bindings would need their own library
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace workcell::cli {

const MpiWorld& MpiWorld::get() {
  static const MpiWorld world;
  return world;
}

#ifdef WORKCELL_HAS_MPI

MpiWorld::MpiWorld() {
  // Open MPI's mpirun sets these for every rank it starts
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("PMIX_RANK") == nullptr) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  started_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  if (started_) MPI_Finalize();
}

void MpiWorld::barrier() const {
  if (started_) MPI_Barrier(MPI_COMM_WORLD);
}

void MpiWorld::abortAll(int code) const {
  if (started_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

std::vector<std::string> MpiWorld::gatherToRoot(const std::string& text) const {
  if (!started_) return {text};
  if (text.size() > static_cast<std::size_t>(INT32_MAX)) throw std::runtime_error("sweep: a rank's rows exceed 2 GB");
  const int length = static_cast<int>(text.size());
  std::vector<int> lengths(static_cast<std::size_t>(size_));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<std::size_t>(size_), 0);
  long long total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
    total += lengths[static_cast<std::size_t>(r)];
  }
  if (total > INT32_MAX) throw std::runtime_error("sweep: the ranks' rows exceed 2 GB");
  std::string all(rank_ == 0 ? static_cast<std::size_t>(total) : 0, '\0');
  MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (rank_ != 0) return {};
  std::vector<std::string> out;
  for (int r = 0; r < size_; ++r) {
    out.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                             static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])));
  }
  return out;
}

#else

MpiWorld::MpiWorld() = default;
MpiWorld::~MpiWorld() = default;
void MpiWorld::barrier() const {}
void MpiWorld::abortAll(int) const {}
std::vector<std::string> MpiWorld::gatherToRoot(const std::string& text) const { return {text}; }

#endif

}  // namespace workcell::cli
