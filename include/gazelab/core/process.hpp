#pragma once
// Child processes: the report script, and the scenario runs of `gazelab test` and `gazelab sweep` (one process per
// run, so that a crash or a GL context stays in its own process).

#include <sys/types.h>

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace gazelab {

struct ProcessSpec {
  std::vector<std::string> argv;           // argv[0] is the program's path
  std::map<std::string, std::string> env;  // set in the child on top of this process's environment
  std::filesystem::path output;            // the child's stdout and stderr, appended; empty: captured (see run)
};

// Starts the child. Throws std::runtime_error when it cannot be started.
pid_t spawn(const ProcessSpec& spec);

// Waits for a child: its exit status, or 128 + the signal that ended it.
int wait_for(pid_t pid);

// Like waitpid(WNOHANG): true and the status once the child has ended, false while it runs.
bool poll_exit(pid_t pid, int& status);

// Runs the child to its end and returns its exit status; when spec.output is empty its stdout and stderr are
// captured into captured.
int run_process(const ProcessSpec& spec, std::string* captured = nullptr);

// This program's own executable, by its path (for scripts that start it later, such as Slurm jobs).
std::filesystem::path self_executable();
// The same for a child started now: /proc/self/exe, which still starts this very binary when a rebuild has
// replaced the file during a long suite or sweep.
std::filesystem::path self_for_spawn();

// The cores this process may use (its CPU affinity).
int usable_cores();

// The environment that keeps `jobs` runs side by side from oversubscribing the cores: Mesa's software renderer
// (llvmpipe) gets cores / jobs threads each.
std::map<std::string, std::string> renderer_threads_env(int jobs);

// Runs the children, at most `jobs` at a time, in their order. started(i) and finished(i, status) report each
// (finished is also told the status of a child that could not start: 127). Once *interrupt is set no more start and
// the running ones get SIGINT (SIGTERM 10 s later, SIGKILL 20 s later), and are waited for. Returns every child's
// status, -1 for those never started.
// timeout_s > 0: a child running longer gets SIGINT (SIGKILL 10 s later), and its status is kTimedOut.
constexpr int kTimedOut = 124;
std::vector<int> run_pool(const std::vector<ProcessSpec>& specs, int jobs, const std::atomic<bool>* interrupt,
                          const std::function<void(size_t)>& started, const std::function<void(size_t, int)>& finished,
                          double timeout_s = 0.0);

}  // namespace gazelab
