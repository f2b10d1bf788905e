#pragma once
// Runs a program as a child process, without a shell in between (so a
// whole-process timing is the program's own start-up and work), and returns
// its exit status, standard output and CPU time (user + system, from wait4:
// on a machine shared with other jobs, the wall clock also counts waiting);
// its standard error goes to /dev/null.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>  // environ

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace bench {

struct ChildResult {
  int status;  // the exit status, or -1 if the child did not exit normally
  std::string out;
  double cpu_seconds = 0;
};

inline ChildResult run_child(const std::vector<std::string>& argv) {
  std::array<int, 2> pipe_ends{};
  if (::pipe(pipe_ends.data()) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_ends[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_ends[0]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));  // NOLINT(cppcoreguidelines-pro-type-const-cast): POSIX API
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_ends[1]);
  std::string out;
  if (spawned == 0) {
    std::array<char, 4096> buffer{};
    ssize_t n = 0;
    while ((n = ::read(pipe_ends[0], buffer.data(), buffer.size())) > 0) out.append(buffer.data(), static_cast<size_t>(n));
  }
  ::close(pipe_ends[0]);
  if (spawned != 0) return {-1, "", 0};
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, seconds(usage.ru_utime) + seconds(usage.ru_stime)};
}

}  // namespace bench
