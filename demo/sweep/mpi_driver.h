// avalon-sweep under MPI (Open MPI's mpirun, Slurm's srun): rank 0 hands out runs one at a time
// and gathers the rows; every other rank runs each run it is given in a forked child (worker.h),
// so a run whose child dies is reported back and handed out again. Rank 0 alone writes the
// database, so a resumed sweep skips the rows already written as the local one does.
//
// A rank that dies itself (not its child) ends the MPI job: Open MPI aborts the other ranks. The
// rows written until then are kept, and running the same command again resumes.
#pragma once

#include <functional>
#include <vector>

#include "worker.h"

namespace avalon::sweep {

/// True when this process was started by an MPI launcher (mpirun, srun) with more than one rank.
bool LaunchedByMpi();

class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Rank 0: hands `runs` to ranks 1..size-1, calling on_attempt for every attempt; retries a run
  /// whose worker's child died up to kMaxAttempts times; then tells every worker to stop.
  void Dispatch(const std::vector<int>& runs,
                const std::function<void(const Attempt&)>& on_attempt);
  /// Ranks > 0: runs what rank 0 sends until it says stop.
  void Serve(const Sweep& sweep);
  /// Every rank: true only when all ranks pass true (rank 0 shares whether the sweep loaded).
  bool AllAgree(bool ok);

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace avalon::sweep
