// Starts a command in the background and signals or waits for it: for the tests that interrupt
// `nimbus` mid-run (SIGINT/SIGTERM) or change its folder while it renders. run_command.h runs a
// command to completion instead.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

struct Spawned {
  pid_t pid = -1;
};

// Runs `command` with sh, which execs it, so the returned pid is the command's own (nimbus names
// its temporaries after it). Its stdout and stderr go to `log`.
inline Spawned spawn_command(const std::string& command, const std::string& log) {
  const std::string line = "exec " + command + " >'" + log + "' 2>&1";
  Spawned s;
  s.pid = fork();
  if (s.pid == 0) {
    execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return s;
}

// The exit code, 1000 + the signal when a signal ended it, or -1 when it is still running after
// `timeout` (then it is killed).
inline int wait_for_exit(const Spawned& s, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (waitpid(s.pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > end) {
      kill(s.pid, SIGKILL);
      waitpid(s.pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

// Whether the process has exited (reaping it is left to wait_for_exit).
inline bool has_exited(const Spawned& s) {
  siginfo_t info{};
  return waitid(P_PID, s.pid, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == s.pid;
}
