#pragma once
// One campaign across the ranks of an MPI job (`mpirun -n N faultbench campaign FILE --out DIR`,
// or `srun` under Slurm). Rank 0 trains or loads the model, owns the queue of evaluation runs and
// the one results database: it hands out a run to each rank that asks, as ranks finish (runs
// differ in length), stores each returned run in its own transaction (so `--resume` works as on
// one process), evaluates runs itself on a thread beside the queue, and writes the results and
// report. The other ranks load the model from rank 0's path (a file system every node sees) and
// evaluate the runs they are given. Every run has its own seed, so the results do not depend on
// the number of ranks or on which rank ran what.

#include <optional>

#include "scenarios/campaign.h"
#include "scenarios/campaign_runner.h"

namespace faultbench::cluster {

// MPI for the life of the object (MPI_Init_thread with MPI_THREAD_FUNNELED: only the thread that
// made it calls MPI).
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank of the job with exit code `code` (a failure on one rank must not leave the
  // others waiting for it).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

// Runs the campaign on every rank of the session; options as run_campaign's (options.jobs and
// options.farm are the ranks' business: each rank evaluates one run at a time). Returns the
// result on rank 0, nullopt on the others. Throws as run_campaign on the rank that failed; the
// caller aborts the job (MpiSession::abort) so that no rank waits for it.
std::optional<scenarios::CampaignResult> run_campaign_on_ranks(
    const scenarios::CampaignSpec& campaign, scenarios::CampaignOptions options,
    const MpiSession& session);

}  // namespace faultbench::cluster
