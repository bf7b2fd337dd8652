#pragma once
// The MPI ranks of this process, for the subcommands that spread work over them (`granular
// sweep`, `paper`): rank and size of MPI_COMM_WORLD when app/main.cpp initialised MPI (an
// mpirun launch), one rank otherwise; the barrier; and the workers per rank when none are
// asked for (ranks sharing a machine share its cores).
#include <functional>

namespace lf::app {

struct MpiRanks {
  int rank = 0, ranks = 1;
  std::function<void()> barrier;  // empty without MPI
  int default_workers = 0;        // 0: no MPI (the caller's own default applies)
};

MpiRanks mpi_ranks();

}  // namespace lf::app
