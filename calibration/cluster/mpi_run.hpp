// A campaign run by the ranks of an MPI job (docs/cluster.md). Rank 0 holds the results folder and the
// packing cache; the packings the cache lacks are made over the ranks, and every rank gets every bed's
// (packings.hpp). Rank 0 then hands the impacts out one at a time,
// costliest first, to whichever thread of whichever rank is free (its own among them), and appends each
// result as it arrives; the finished files are sorted by id, so they are those of a one-process run, bit
// for bit, whatever the number of ranks. Only MPI's main thread calls MPI (MPI_THREAD_FUNNELED), and it
// waits by polling with short naps (messages.hpp).
//
// Stopping: SIGINT or SIGTERM on rank 0 stops the handing out, on another rank that rank's taking; the
// impacts in flight finish and are written. A rank killed outright takes the job with it (mpirun ends
// every rank): what rank 0 wrote before is intact, and --resume completes the run on any number of ranks.
#ifndef CLUSTER_MPI_RUN_HPP
#define CLUSTER_MPI_RUN_HPP

#include "campaign/runner.hpp"

#include <functional>

namespace cluster {

/// MPI for the life of the object: initialised with MPI_THREAD_FUNNELED, finalised on destruction.
class MpiEnvironment {
 public:
  MpiEnvironment();
  ~MpiEnvironment();
  MpiEnvironment(const MpiEnvironment&) = delete;
  MpiEnvironment& operator=(const MpiEnvironment&) = delete;
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }

 private:
  int rank_ = 0;
  int ranks_ = 1;
};

/// Runs `spec` over the mpi's ranks with `options` (threads per rank; 0: this node's cores shared
/// among its ranks). On rank 0, `report` turns the run's summary into the exit status (and says what
/// the run did), which every rank then returns. When rank 0 throws after telling the others (bad input,
/// a failed write of results, an impact's DEM error on any rank), they return 0 and rank 0's exception
/// propagates: it alone reports the error. An error that no other rank can hear of (a pour failing on
/// some rank, a packing rank 0 cannot cache) is printed by its rank, which then ends the job
/// (MPI_Abort, status 1).
int run_campaign_on_ranks(const MpiEnvironment& mpi, const campaign::CampaignSpec& spec,
                          const campaign::RunOptions& options,
                          const std::function<int(const campaign::RunSummary&)>& report);

}  // namespace cluster

#endif
