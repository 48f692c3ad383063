#include "cluster/mpi_campaign.h"

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "base/error.h"
#include "diagnosis/model_directory.h"

namespace faultbench::cluster {

using scenarios::CampaignResult;
using scenarios::CampaignSpec;
using scenarios::FarmedRun;
using scenarios::RunsProgress;

namespace {

// The messages between rank 0 and the others.
enum Tag : int {
  kTagModel = 1,    // 0 -> rank: the model directory's path; empty: there is nothing to do
  kTagRequest = 2,  // rank -> 0: give me a run
  kTagRun = 3,      // 0 -> rank: a run's index (std::uint64_t), or kNoMoreRuns
  kTagResult = 4,   // rank -> 0: the run's index (8 bytes) then its results database; asks again
  kTagError = 5,    // rank -> 0: why the rank could not go on
};
constexpr std::uint64_t kNoMoreRuns = std::numeric_limits<std::uint64_t>::max();

// Waits for a message without spinning a core: OpenMPI's blocking receive busy-polls, which,
// with as many ranks as cores, takes a core from a run. A run lasts seconds; 1 ms is nothing.
MPI_Status wait_for_message(int source, int tag) {
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::vector<unsigned char> receive_bytes(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

void send_bytes(const void* data, std::size_t size, int to, int tag) {
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw base::InputError("a message of " + std::to_string(size) + " bytes is too large for MPI");
  MPI_Send(data, static_cast<int>(size), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

void send_text(const std::string& text, int to, int tag) {
  send_bytes(text.data(), text.size(), to, tag);
}

void send_run(std::uint64_t run_index, int to) {
  MPI_Send(&run_index, 1, MPI_UINT64_T, to, kTagRun, MPI_COMM_WORLD);
}

// Rank 0's side: the queue, a thread evaluating runs here, and the loop that serves the others.
class MpiRunFarm : public scenarios::RunFarm {
 public:
  explicit MpiRunFarm(int ranks) : ranks_(ranks) {}

  // Whether the other ranks were told the model (or that there is nothing to do).
  bool started() const { return started_; }
  // Tells the other ranks there is nothing to do, when the campaign ended before any run.
  void release_workers() {
    for (int r = 1; r < ranks_ && !started_; ++r) send_text("", r, kTagModel);
    started_ = true;
  }

  void evaluate(const std::string& model_dir, const std::vector<FarmedRun>& runs,
                const std::function<void(std::size_t)>& evaluate_here,
                const std::function<void(const std::vector<unsigned char>&, std::size_t)>& store,
                const RunsProgress& progress) override {
    for (std::size_t i = 0; i < runs.size(); ++i)
      (runs[i].anywhere ? anywhere_ : stay_).push_back(i);
    total_ = runs.size();
    for (int r = 1; r < ranks_; ++r) send_text(model_dir, r, kTagModel);
    started_ = true;

    std::thread local([&] {
      try {
        while (const std::optional<std::size_t> next = take(true)) {
          evaluate_here(*next);
          finished(progress);
        }
      } catch (...) {
        fail(std::current_exception());
      }
    });
    try {
      serve(runs, store, progress);
    } catch (...) {
      fail(std::current_exception());
    }
    local.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  // The next run for this rank (stay-runs first: they are the longest) or for another.
  std::optional<std::size_t> take(bool here) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_) return std::nullopt;
    std::deque<std::size_t>* from = here && !stay_.empty() ? &stay_ : &anywhere_;
    if (from->empty()) return std::nullopt;
    const std::size_t next = from->front();
    from->pop_front();
    return next;
  }
  void finished(const RunsProgress& progress) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (progress) progress(done_, total_);
  }
  void fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::move(e);
  }
  bool over(int serving) {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_ || (done_ == total_ && serving == 0);
  }

  // Answers the other ranks until every run is stored and every rank is told there is no more.
  void serve(const std::vector<FarmedRun>& runs,
             const std::function<void(const std::vector<unsigned char>&, std::size_t)>& store,
             const RunsProgress& progress) {
    int serving = ranks_ - 1;
    std::vector<std::optional<std::size_t>> given(static_cast<std::size_t>(ranks_));
    const auto hand_out = [&](int rank) {
      std::optional<std::size_t> next = take(false);
      given[static_cast<std::size_t>(rank)] = next;
      send_run(next ? runs[*next].run_index : kNoMoreRuns, rank);
      if (!next) --serving;
    };
    while (!over(serving)) {
      int arrived = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
      if (!arrived) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const int rank = status.MPI_SOURCE;
      const std::vector<unsigned char> bytes = receive_bytes(status);
      if (status.MPI_TAG == kTagError) {
        throw base::InputError("rank " + std::to_string(rank) + ": " +
                               std::string(bytes.begin(), bytes.end()));
      }
      if (status.MPI_TAG == kTagResult) {
        const std::optional<std::size_t> run = given[static_cast<std::size_t>(rank)];
        std::uint64_t index = 0;
        if (!run || bytes.size() < sizeof index)
          throw base::InputError("rank " + std::to_string(rank) + " sent a result not asked for");
        std::memcpy(&index, bytes.data(), sizeof index);
        if (index != runs[*run].run_index)
          throw base::InputError("rank " + std::to_string(rank) + " sent run " +
                                 std::to_string(index) + " for run " +
                                 std::to_string(runs[*run].run_index));
        store(std::vector<unsigned char>(bytes.begin() + sizeof index, bytes.end()), *run);
        finished(progress);
      }
      hand_out(rank);  // a request, or a result that asks again
    }
  }

  int ranks_;
  bool started_ = false;
  std::mutex mutex_;
  std::deque<std::size_t> stay_, anywhere_;
  std::size_t total_ = 0, done_ = 0;
  std::exception_ptr error_;
};

// Every rank but 0: waits for the model, then evaluates the runs it is given until told to stop.
void serve_as_worker(const CampaignSpec& campaign,
                     const std::optional<diagnosis::ExternalDiagnoserOptions>& external) {
  const std::vector<unsigned char> model = receive_bytes(wait_for_message(0, kTagModel));
  if (model.empty()) return;
  try {
    const diagnosis::ModelBundle bundle =
        diagnosis::load_model_bundle(std::string(model.begin(), model.end()));
    send_bytes(nullptr, 0, 0, kTagRequest);
    for (;;) {
      wait_for_message(0, kTagRun);
      std::uint64_t index = 0;
      MPI_Recv(&index, 1, MPI_UINT64_T, 0, kTagRun, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index == kNoMoreRuns) return;
      const std::vector<unsigned char> db =
          scenarios::evaluate_campaign_run(campaign, index, bundle, external);
      std::vector<unsigned char> message(sizeof index);
      std::memcpy(message.data(), &index, sizeof index);
      message.insert(message.end(), db.begin(), db.end());
      send_bytes(message.data(), message.size(), 0, kTagResult);
    }
  } catch (const std::exception& e) {
    send_text(e.what(), 0, kTagError);
    throw;
  }
}

}  // namespace

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw base::InputError("this MPI cannot run a thread beside the one that calls it");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return; this is for the compiler
}

std::optional<CampaignResult> run_campaign_on_ranks(const CampaignSpec& campaign,
                                                    scenarios::CampaignOptions options,
                                                    const MpiSession& session) {
  if (session.rank() != 0) {
    serve_as_worker(campaign, options.external);
    return std::nullopt;
  }
  MpiRunFarm farm(session.size());
  options.farm = &farm;
  CampaignResult result = scenarios::run_campaign(campaign, options);
  farm.release_workers();
  return result;
}

}  // namespace faultbench::cluster
