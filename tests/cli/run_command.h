#pragma once
// Running programs from the command-line tests: a shell command's status and output, and a
// child process started directly (to be signalled or waited for).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace uav::test {

struct CommandResult {
  int status = -1;  ///< the exit status, -1 when killed by a signal or not started
  std::string out;  ///< stdout and stderr together
};

/// Runs a shell command; its stdout and stderr together.
inline CommandResult runCommand(const std::string& command) {
  CommandResult r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

#ifdef UAVSIM_EXE
/// Runs this build's uavsim program (UAVSIM_EXE, the test target's definition) with args, given
/// as the shell would take them.
inline CommandResult uavsim(const std::string& args) {
  return runCommand(std::string(UAVSIM_EXE) + " " + args);
}
#endif

/// The bytes of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Starts `args` (args[0] a path) with stdout and stderr sent to /dev/null; returns its pid.
inline pid_t startQuietly(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))
    _exit(126);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  _exit(127);
}

}  // namespace uav::test
