#include "gazelab/core/process.hpp"

#include <fcntl.h>
#include <sched.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace gazelab {
namespace {

// posix_spawn with the extra variables, stdout and stderr to fd (or inherited when fd < 0).
pid_t start(const ProcessSpec& spec, int fd, int close_fd) {
  if (spec.argv.empty()) throw std::runtime_error("no program to start");
  std::vector<std::string> args = spec.argv;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> vars;
  for (char** e = environ; *e; ++e) {
    const std::string var = *e;
    if (!spec.env.count(var.substr(0, var.find('=')))) vars.push_back(var);
  }
  for (const auto& [k, v] : spec.env) vars.push_back(k + "=" + v);
  std::vector<char*> envp;
  for (auto& v : vars) envp.push_back(v.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (fd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, fd, STDERR_FILENO);
  }
  if (close_fd >= 0) posix_spawn_file_actions_addclose(&actions, close_fd);
  pid_t pid = 0;
  // A bare name (sbatch) is looked up in PATH.
  const bool bare = args[0].find('/') == std::string::npos;
  const int rc =
      (bare ? posix_spawnp : posix_spawn)(&pid, args[0].c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

int decode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

}  // namespace

pid_t spawn(const ProcessSpec& spec) {
  if (spec.output.empty()) return start(spec, -1, -1);
  const int fd = open(spec.output.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + spec.output.string() + ": " + std::strerror(errno));
  try {
    const pid_t pid = start(spec, fd, -1);
    close(fd);
    return pid;
  } catch (...) {
    close(fd);
    throw;
  }
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for a child process failed");
  return decode(status);
}

bool poll_exit(pid_t pid, int& status) {
  int raw = 0;
  const pid_t r = waitpid(pid, &raw, WNOHANG);
  if (r == 0 || (r < 0 && errno == EINTR)) return false;
  if (r < 0) throw std::runtime_error("waiting for a child process failed");
  status = decode(raw);
  return true;
}

int run_process(const ProcessSpec& spec, std::string* captured) {
  if (!spec.output.empty() || !captured) return wait_for(spawn(spec));
  int pipe_fd[2];
  if (pipe2(pipe_fd, O_CLOEXEC) != 0) throw std::runtime_error("cannot start " + spec.argv.at(0));
  pid_t pid = 0;
  try {
    pid = start(spec, pipe_fd[1], pipe_fd[0]);
  } catch (...) {
    close(pipe_fd[0]);
    close(pipe_fd[1]);
    throw;
  }
  close(pipe_fd[1]);
  std::array<char, 4096> buf{};
  for (ssize_t n; (n = read(pipe_fd[0], buf.data(), buf.size())) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    captured->append(buf.data(), static_cast<size_t>(n));
  }
  close(pipe_fd[0]);
  return wait_for(pid);
}

std::filesystem::path self_executable() { return std::filesystem::read_symlink("/proc/self/exe"); }

std::filesystem::path self_for_spawn() { return "/proc/self/exe"; }

int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  const int n = CPU_COUNT(&set);
  return n > 0 ? n : 1;
}

std::map<std::string, std::string> renderer_threads_env(int jobs) {
  return {{"LP_NUM_THREADS", std::to_string(std::max(1, usable_cores() / std::max(1, jobs)))}};
}

std::vector<int> run_pool(const std::vector<ProcessSpec>& specs, int jobs, const std::atomic<bool>* interrupt,
                          const std::function<void(size_t)>& started, const std::function<void(size_t, int)>& finished,
                          double timeout_s) {
  using clock = std::chrono::steady_clock;
  std::vector<int> status(specs.size(), -1);
  std::vector<std::pair<size_t, pid_t>> running;
  std::vector<clock::time_point> began(specs.size());
  std::vector<int> overdue(specs.size(), 0);  // signals sent for the time limit: SIGINT, then SIGKILL (10 s)
  // Whatever happens here (a callback that throws), no child is left running or unreaped.
  struct Reaper {
    std::vector<std::pair<size_t, pid_t>>& children;
    ~Reaper() {
      for (const auto& c : children) {
        kill(c.second, SIGKILL);
        int st = 0;
        waitpid(c.second, &st, 0);
      }
    }
  } reaper{running};
  size_t next = 0;
  std::optional<clock::time_point> stopping;  // when the interrupt came
  int sent = 0;                               // signals sent since: SIGINT, then SIGTERM (10 s), SIGKILL (20 s)
  while (next < specs.size() || !running.empty()) {
    const bool stop = interrupt && interrupt->load();
    if (stop) {
      if (!stopping) stopping = clock::now();
      const double waited = std::chrono::duration<double>(clock::now() - *stopping).count();
      const int want = waited >= 20.0 ? 3 : waited >= 10.0 ? 2 : 1;
      if (want > sent) {
        for (const auto& r : running) kill(r.second, want == 1 ? SIGINT : want == 2 ? SIGTERM : SIGKILL);
        sent = want;
      }
      next = specs.size();
    }
    while (!stop && next < specs.size() && static_cast<int>(running.size()) < std::max(1, jobs)) {
      const size_t i = next++;
      try {
        running.emplace_back(i, spawn(specs[i]));
        began[i] = clock::now();
      } catch (const std::runtime_error&) {
        status[i] = 127;
        if (finished) finished(i, 127);
        continue;
      }
      if (started) started(i);
    }
    if (timeout_s > 0)
      for (const auto& [i, pid] : running) {
        const double age = std::chrono::duration<double>(clock::now() - began[i]).count();
        const int want = age >= timeout_s + 10.0 ? 2 : age >= timeout_s ? 1 : 0;
        if (want > overdue[i]) {
          kill(pid, want == 1 ? SIGINT : SIGKILL);
          overdue[i] = want;
        }
      }
    for (auto it = running.begin(); it != running.end();) {
      int st = 0;
      if (poll_exit(it->second, st)) {
        const size_t i = it->first;
        it = running.erase(it);
        if (overdue[i]) st = kTimedOut;
        status[i] = st;
        if (finished) finished(i, st);
      } else {
        ++it;
      }
    }
    if (!running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return status;
}

}  // namespace gazelab
