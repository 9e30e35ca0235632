#include "optimize/sweep/mpi_world.hpp"

#include <cstdlib>
#include <cstring>
#include <stdexcept>

#ifdef DCTSYNC_WITH_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#include <mpi.h>
#endif

namespace dctsync::optimize::sweep {
namespace {

MpiWorld world;

#ifdef DCTSYNC_WITH_MPI
bool initialised = false;
constexpr int kCaseTag = 7;
void Check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}
#endif

}  // namespace

MpiWorld StartMpi(int* argc, char*** argv) {
#ifdef DCTSYNC_WITH_MPI
  // Only under mpirun (OpenMPI sets OMPI_COMM_WORLD_SIZE, PMIx launchers PMIX_RANK): a singleton
  // initialisation would start a runtime for a one-process world.
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK")) return world;
  int provided = 0;
  Check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  initialised = true;
  // PMPI_ names for these two: Debian's sequential MUMPS (linked through Ipopt) defines stub
  // MPI_Comm_rank and MPI_Finalize that would shadow Open MPI's (every rank would be rank 0).
  PMPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
#else
  (void)argc;
  (void)argv;
#endif
  return world;
}

void StopMpi() {
#ifdef DCTSYNC_WITH_MPI
  if (initialised) PMPI_Finalize();
  initialised = false;
#endif
}

MpiWorld CurrentMpiWorld() { return world; }

long long BroadcastFromRoot(long long value) {
#ifdef DCTSYNC_WITH_MPI
  if (world.size > 1) Check(MPI_Bcast(&value, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
#endif
  return value;
}

void SendCase(std::size_t position, const CaseOutput& output) {
#ifdef DCTSYNC_WITH_MPI
  // One message: position, failed rows, then the rows' bytes.
  std::string message(2 * sizeof(unsigned long long), '\0');
  const unsigned long long head[2] = {position, static_cast<unsigned long long>(output.failed_rows)};
  std::memcpy(message.data(), head, sizeof head);
  message += output.rows;
  Check(MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kCaseTag, MPI_COMM_WORLD), "MPI_Send");
#else
  (void)position;
  (void)output;
  throw std::logic_error("SendCase without MPI");
#endif
}

std::pair<std::size_t, CaseOutput> ReceiveCase() {
#ifdef DCTSYNC_WITH_MPI
  MPI_Status status;
  Check(MPI_Probe(MPI_ANY_SOURCE, kCaseTag, MPI_COMM_WORLD, &status), "MPI_Probe");
  int bytes = 0;
  MPI_Get_count(&status, MPI_CHAR, &bytes);
  std::string message(static_cast<std::size_t>(bytes), '\0');
  Check(MPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kCaseTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  unsigned long long head[2];
  std::memcpy(head, message.data(), sizeof head);
  return {static_cast<std::size_t>(head[0]), CaseOutput{message.substr(sizeof head), static_cast<int>(head[1])}};
#else
  throw std::logic_error("ReceiveCase without MPI");
#endif
}

}  // namespace dctsync::optimize::sweep
