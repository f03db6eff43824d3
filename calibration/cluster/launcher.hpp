// Whether this process is one rank of an MPI job, from what the launchers (Open MPI's mpirun, MPICH's
// mpiexec, Slurm's srun with PMI or PMIx) put in each rank's environment. Needs no MPI: a build without
// it can still tell a user who started it under mpirun that its ranks would not cooperate.
#ifndef CLUSTER_LAUNCHER_HPP
#define CLUSTER_LAUNCHER_HPP

#include <cstdlib>
#include <optional>
#include <string>

namespace cluster {

struct Launch {
  bool by_mpi = false;           ///< some launcher's variable is set
  std::optional<int> ranks;      ///< the job's size, when the launcher says it
};

inline Launch mpi_launch() {
  Launch launch;
  for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* value = std::getenv(size)) {
      launch.by_mpi = true;
      try {
        launch.ranks = std::stoi(value);
      } catch (const std::exception&) {
      }
      return launch;
    }
  }
  launch.by_mpi = std::getenv("PMIX_RANK") != nullptr;
  return launch;
}

}  // namespace cluster

#endif
