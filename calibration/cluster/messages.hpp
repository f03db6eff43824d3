// The messages between the ranks of a campaign's MPI job, and how a rank waits for them: by polling
// with short naps, since a blocking MPI call (Open MPI's receive, a collective) spins a core that the
// impacts, or another rank's pour, need. Only a rank's main thread calls these (MPI_THREAD_FUNNELED).
#ifndef CLUSTER_MESSAGES_HPP
#define CLUSTER_MESSAGES_HPP

#include <mpi.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cluster {

// Rank 0 receives requests, results, failures and farewells; the others receive the setup's verdict,
// task ids and the run's end.
enum Tag : int { tag_request = 1, tag_result, tag_failure, tag_done, tag_setup, tag_tasks, tag_end };

/// What a rank waiting for a message does between looks: a millisecond is nothing beside an impact's
/// second. A rank whose launcher is gone (mpirun killed, or ended at a time limit before its ranks)
/// ends there with status 130: no peer is left to answer, and every result rank 0 received is already
/// in its files.
void nap();

std::optional<MPI_Status> probe(int source, int tag);
MPI_Status wait_for_message(int source, int tag);

std::string receive_text(const MPI_Status& status);
void send_text(const std::string& text, int to, int tag);
int receive_int(const MPI_Status& status);
void send_int(int value, int to, int tag);
std::vector<std::int64_t> receive_ids(const MPI_Status& status);
void send_ids(const std::vector<std::int64_t>& ids, int to, int tag);

/// `text` from rank `root` to every rank (collective: every rank calls it in the same order), waiting
/// by naps. Throws std::length_error beyond MPI's 2 GB count, on every rank.
void broadcast_text(std::string& text, int root);

}  // namespace cluster

#endif
