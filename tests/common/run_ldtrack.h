#pragma once
// Runs the built ldtrack binary (its path is the test's LDTRACK_BINARY compile definition) and
// captures what it prints, for end-to-end CLI tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ldt::testing {

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// Runs `<ldtrack binary> <args>` through the shell; exit_code is -1 if it did not exit normally.
inline RunResult RunLdtrack(const std::string& args) {
  const std::string cmd = std::string(LDTRACK_BINARY) + " " + args + " 2>&1";
  RunResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace ldt::testing
