#include "mpi_driver.h"

#include <mpi.h>
#include <poll.h>

#include <chrono>
#include <cstdlib>
#include <deque>
#include <stdexcept>
#include <string>
#include <thread>

namespace avalon::sweep {
namespace {

constexpr int kTagRun = 1;     // rank 0 → worker: int[2] {run, attempt}
constexpr int kTagStop = 2;    // rank 0 → worker: no more runs
constexpr int kTagResult = 3;  // worker → rank 0: text, see EncodeAttempt

// Open MPI's blocking calls spin on the CPU; on a machine whose cores run the simulations, a rank
// that waits polls gently instead.
void Nap() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }

MPI_Status WaitFor(int source, int tag) {
  while (true) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
    if (flag) return status;
    Nap();
  }
}

std::string EncodeAttempt(const Attempt& a) {
  char head[96];
  std::snprintf(head, sizeof head, "%d\t%d\t%a\t", a.run, a.attempt, a.wall_seconds);
  return head + a.death + "\t" + (a.outcome ? Encode(*a.outcome) : std::string());
}

Attempt DecodeAttempt(const std::string& text) {
  Attempt a;
  std::size_t p[4];
  p[0] = text.find('\t');
  for (int i = 1; i < 4; ++i)
    p[i] = p[i - 1] == std::string::npos ? p[i - 1] : text.find('\t', p[i - 1] + 1);
  if (p[3] == std::string::npos) throw std::runtime_error("avalon-sweep: malformed MPI message");
  a.run = std::stoi(text.substr(0, p[0]));
  a.attempt = std::stoi(text.substr(p[0] + 1, p[1] - p[0] - 1));
  a.wall_seconds = std::strtod(text.substr(p[1] + 1, p[2] - p[1] - 1).c_str(), nullptr);
  a.death = text.substr(p[2] + 1, p[3] - p[2] - 1);
  const std::string line = text.substr(p[3] + 1);
  if (!line.empty()) a.outcome = Decode(line);
  if (!line.empty() && !a.outcome) a.death = "sent a malformed outcome";
  return a;
}

}  // namespace

bool LaunchedByMpi() {
  for (const char* name :
       {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

MpiSession::MpiSession(int* argc, char*** argv) {
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

bool MpiSession::AllAgree(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

void MpiSession::Dispatch(const std::vector<int>& runs,
                          const std::function<void(const Attempt&)>& on_attempt) {
  std::deque<std::pair<int, int>> queue;
  for (int r : runs) queue.emplace_back(r, 1);
  int active = 0;
  auto hand_out = [&](int worker) {
    if (queue.empty()) {
      MPI_Send(nullptr, 0, MPI_INT, worker, kTagStop, MPI_COMM_WORLD);
      return false;
    }
    const int job[2] = {queue.front().first, queue.front().second};
    queue.pop_front();
    MPI_Send(job, 2, MPI_INT, worker, kTagRun, MPI_COMM_WORLD);
    return true;
  };
  for (int w = 1; w < size_; ++w) active += hand_out(w) ? 1 : 0;
  while (active > 0) {
    MPI_Status status = WaitFor(MPI_ANY_SOURCE, kTagResult);
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(std::size_t(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    const Attempt a = DecodeAttempt(text);
    on_attempt(a);
    if (!a.outcome && a.attempt < kMaxAttempts) queue.emplace_front(a.run, a.attempt + 1);
    if (!hand_out(status.MPI_SOURCE)) --active;
  }
}

void MpiSession::Serve(const Sweep& sweep) {
  const std::string rank = "rank " + std::to_string(rank_);
  while (true) {
    const MPI_Status status = WaitFor(0, MPI_ANY_TAG);
    if (status.MPI_TAG == kTagStop) {
      MPI_Recv(nullptr, 0, MPI_INT, 0, kTagStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    int job[2];
    MPI_Recv(job, 2, MPI_INT, 0, kTagRun, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    ChildRun child(sweep, job[0], job[1]);
    while (!child.ReadAvailable()) {
      pollfd fd{child.fd(), POLLIN, 0};
      poll(&fd, 1, -1);
    }
    const std::string text = EncodeAttempt(child.Finish());
    MPI_Send(text.data(), int(text.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
  }
}

}  // namespace avalon::sweep
