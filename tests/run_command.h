// Runs a command as a user would from a shell and captures what it prints: for the tests that
// drive the `nimbus` executable (CLI, demo, profile and bench, pinned plans).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

struct CommandResult {
  int exit_code = -1;  // -1: it could not be started, or a signal ended it
  std::string output;  // stdout, and stderr too unless discarded
};

// Runs `command` with sh; with `merge_stderr` its stderr joins the output, otherwise it is
// discarded.
inline CommandResult run_command(const std::string& command, bool merge_stderr = true) {
  const std::string cmd = command + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  CommandResult run;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) run.output.append(buf.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// `nimbus ARGS`, the executable under test.
inline CommandResult run_nimbus(const std::string& args, bool merge_stderr = true) {
  return run_command(std::string(NIMBUS_BINARY) + " " + args, merge_stderr);
}

// run_command, again when xvfb-run failed to remove its temporary folder afterwards: it then
// exits 5 whatever the command did (seen with several X servers starting at once).
inline CommandResult run_command_retrying_xvfb(const std::string& command) {
  CommandResult r;
  for (int attempt = 0; attempt < 3; ++attempt) {
    r = run_command(command);
    if (r.output.find("xvfb-run: error: problem while cleaning up") == std::string::npos) break;
  }
  return r;
}
