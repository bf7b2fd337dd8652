#include "app/mpi_ranks.hpp"

#include <algorithm>
#include <cstdlib>
#include <thread>

#ifdef LF_HAVE_MPI
#include <mpi.h>
#endif

namespace lf::app {

namespace {

int local_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"})
    if (const char* s = std::getenv(v)) return std::max(1, std::atoi(s));
  return 1;
}

}  // namespace

MpiRanks mpi_ranks() {
  MpiRanks r;
#ifdef LF_HAVE_MPI
  int on = 0;
  MPI_Initialized(&on);
  if (on) {
    MPI_Comm_rank(MPI_COMM_WORLD, &r.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &r.ranks);
    r.barrier = [] { MPI_Barrier(MPI_COMM_WORLD); };
    r.default_workers = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / local_ranks());
  }
#endif
  return r;
}

}  // namespace lf::app
