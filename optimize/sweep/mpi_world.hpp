#pragma once
// The MPI side of a sweep (OpenMPI build, -DDCTSYNC_WITH_MPI=ON): rank 0 writes, every rank runs
// its share of the cases and sends each finished case to rank 0. Without MPI, or when the process
// was not started by mpirun, the world is one process and these calls do nothing.

#include <cstddef>
#include <string>

#include "optimize/sweep/sweep_case.hpp"

namespace dctsync::optimize::sweep {

/// This process' place among the processes mpirun started.
struct MpiWorld {
  int rank = 0;
  int size = 1;
};

/// Initialises MPI when mpirun started this process (main thread calls MPI only); returns the world.
MpiWorld StartMpi(int* argc, char*** argv);
/// Finalises MPI if StartMpi initialised it.
void StopMpi();
/// Returns the world StartMpi found (one process before it is called).
MpiWorld CurrentMpiWorld();

/// Returns rank 0's `value` on every rank (collective).
long long BroadcastFromRoot(long long value);
/// Sends a finished case to rank 0 (ranks > 0).
void SendCase(std::size_t position, const CaseOutput& output);
/// Receives the next finished case from any rank > 0 (rank 0; blocks).
std::pair<std::size_t, CaseOutput> ReceiveCase();

}  // namespace dctsync::optimize::sweep
