#include "messages.hpp"

#include <chrono>
#include <climits>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include <unistd.h>

namespace cluster {

namespace {

/// The launcher's process (mpirun, orted, slurmstepd): every rank's parent while the job lives.
const pid_t launcher = getppid();

void wait_for(MPI_Request& request) {
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    nap();
  }
}

}  // namespace

void nap() {
  if (getppid() != launcher) std::_Exit(130);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

std::optional<MPI_Status> probe(int source, int tag) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  return status;
}

MPI_Status wait_for_message(int source, int tag) {
  for (;;) {
    if (const auto status = probe(source, tag)) return *status;
    nap();
  }
}

std::string receive_text(const MPI_Status& status) {
  int n = 0;
  MPI_Get_count(&status, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

int receive_int(const MPI_Status& status) {
  int value = 0;
  MPI_Recv(&value, 1, MPI_INT, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return value;
}

void send_int(int value, int to, int tag) { MPI_Send(&value, 1, MPI_INT, to, tag, MPI_COMM_WORLD); }

std::vector<std::int64_t> receive_ids(const MPI_Status& status) {
  int n = 0;
  MPI_Get_count(&status, MPI_INT64_T, &n);
  std::vector<std::int64_t> ids(static_cast<std::size_t>(n));
  MPI_Recv(ids.data(), n, MPI_INT64_T, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return ids;
}

void send_ids(const std::vector<std::int64_t>& ids, int to, int tag) {
  MPI_Send(ids.data(), static_cast<int>(ids.size()), MPI_INT64_T, to, tag, MPI_COMM_WORLD);
}

void broadcast_text(std::string& text, int root) {
  long long n = static_cast<long long>(text.size());
  MPI_Request request;
  MPI_Ibcast(&n, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD, &request);
  wait_for(request);
  if (n > INT_MAX) throw std::length_error("a packing of over 2 GB cannot be broadcast");
  text.resize(static_cast<std::size_t>(n));
  MPI_Ibcast(text.data(), static_cast<int>(n), MPI_CHAR, root, MPI_COMM_WORLD, &request);
  wait_for(request);
}

}  // namespace cluster
