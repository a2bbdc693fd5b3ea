#include "worker.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <exception>
#include <memory>
#include <system_error>

#include "avalon/scenario/runner.h"

namespace avalon::sweep {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Outcome DeadWorkerOutcome(const std::string& death) {
  Outcome o;
  o.final_phase = "FREE";
  o.category = "worker died";
  o.reason =
      "the worker died on each of " + std::to_string(kMaxAttempts) + " attempts (" + death + ")";
  return o;
}

std::string SimulateRun(const Sweep& sweep, int run) {
  try {
    ScenarioRunner runner(RunScenario(sweep, run));
    runner.Run();
    return Encode(OutcomeOf(runner.Summary()));
  } catch (const std::exception& e) {
    Outcome o;
    o.final_phase = "FREE";
    o.category = "error";
    o.reason = e.what();
    return Encode(o);
  }
}

ChildRun::ChildRun(const Sweep& sweep, int run, int attempt)
    : run_(run), attempt_(attempt), start_(Now()) {
  int fds[2];
  if (pipe(fds) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
  pid_ = fork();
  if (pid_ < 0) {
    const int error = errno;
    close(fds[0]);
    close(fds[1]);
    throw std::system_error(error, std::generic_category(), "fork");
  }
  if (pid_ == 0) {
    // The child: simulate, write one line, and leave without running the parent's atexit
    // handlers or flushing its stdio buffers (they belong to the parent).
    close(fds[0]);
    const std::string line = SimulateRun(sweep, run) + "\n";
    std::size_t written = 0;
    while (written < line.size()) {
      const ssize_t n = write(fds[1], line.data() + written, line.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) _exit(3);
      written += std::size_t(n);
    }
    _exit(0);
  }
  close(fds[1]);
  fd_ = fds[0];
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

ChildRun::~ChildRun() {
  if (fd_ >= 0) close(fd_);
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

bool ChildRun::ReadAvailable() {
  char buffer[4096];
  while (true) {
    const ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n > 0) {
      output_.append(buffer, std::size_t(n));
      continue;
    }
    if (n == 0) return true;
    if (errno == EINTR) continue;
    return errno != EAGAIN && errno != EWOULDBLOCK;
  }
}

Attempt ChildRun::Finish() {
  Attempt a;
  a.run = run_;
  a.attempt = attempt_;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  close(fd_);
  fd_ = -1;
  a.wall_seconds = Now() - start_;
  const std::size_t newline = output_.find('\n');
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && newline != std::string::npos) {
    a.outcome = Decode(output_.substr(0, newline));
  }
  if (!a.outcome) {
    if (WIFSIGNALED(status)) {
      a.death = "killed by signal " + std::to_string(WTERMSIG(status));
    } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
      a.death = "exited with status " + std::to_string(WEXITSTATUS(status));
    } else {
      a.death = "wrote no outcome";
    }
  }
  return a;
}

void RunLocal(const Sweep& sweep, const std::vector<int>& runs, int workers,
              const std::function<void(const Attempt&)>& on_attempt) {
  std::deque<std::pair<int, int>> queue;  // run, attempt
  for (int r : runs) queue.emplace_back(r, 1);
  std::vector<std::unique_ptr<ChildRun>> busy;
  while (!queue.empty() || !busy.empty()) {
    while (int(busy.size()) < workers && !queue.empty()) {
      busy.push_back(std::make_unique<ChildRun>(sweep, queue.front().first, queue.front().second));
      queue.pop_front();
    }
    std::vector<pollfd> fds;
    for (const auto& child : busy) fds.push_back(pollfd{child->fd(), POLLIN, 0});
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "poll");
    }
    for (std::size_t i = fds.size(); i-- > 0;) {
      if (fds[i].revents == 0 || !busy[i]->ReadAvailable()) continue;
      const Attempt a = busy[i]->Finish();
      busy.erase(busy.begin() + std::ptrdiff_t(i));
      on_attempt(a);
      // A dead worker's run goes to the front, so that the table fills in run order.
      if (!a.outcome && a.attempt < kMaxAttempts) queue.emplace_front(a.run, a.attempt + 1);
    }
  }
}

}  // namespace avalon::sweep
