#include "gazelab/report/report_builder.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <stdexcept>

extern char** environ;

namespace gazelab {

void build_report(const std::filesystem::path& script, const std::vector<std::filesystem::path>& runs,
                  const std::optional<std::filesystem::path>& out) {
  if (!std::filesystem::is_regular_file(script))
    throw std::runtime_error("report script not found: " + script.string());
  const char* env = std::getenv("GAZELAB_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  std::vector<std::string> args{python, script.string()};
  if (out) {
    args.push_back("--out");
    args.push_back(out->string());
  }
  for (const auto& r : runs) args.push_back(r.string());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // The script's output (the report's path, or its error) is captured, not mixed into gazelab's own.
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) throw std::runtime_error("cannot start the report script");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fd[1]);
  std::string output;
  std::array<char, 4096> buf{};
  for (ssize_t n; (n = read(pipe_fd[0], buf.data(), buf.size())) > 0;)
    output.append(buf.data(), static_cast<size_t>(n));
  close(pipe_fd[0]);
  if (rc != 0) throw std::runtime_error("cannot run " + python + " for the report");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    while (!output.empty() && output.back() == '\n') output.pop_back();
    const auto last = output.rfind('\n');
    throw std::runtime_error("report failed: " + (last == std::string::npos ? output : output.substr(last + 1)));
  }
}

}  // namespace gazelab
