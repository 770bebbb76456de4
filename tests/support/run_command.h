#pragma once

// Runs a shell command and collects its exit status and output (stdout and stderr),
// for the end-to-end tests of the built binaries.

#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace crass::test {

struct CommandResult {
  /// The exit status; -1 when the command was killed by a signal (a crash).
  int status = -1;
  std::string output;
};

inline CommandResult
runCommand(const std::string& command)
{
  CommandResult r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe)
    return r;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.output.append(buffer.data(), n);
  const int raw = ::pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

} // namespace crass::test
