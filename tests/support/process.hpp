// Other processes in tests: shell commands (exit code, combined output, path quoting, probes for optional tools)
// and a forked child killed mid-write.
#pragma once
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

namespace swesph::testing {

struct CommandOutcome {
  int exit_code = -1;  // -1: the command could not be started, or did not exit normally
  std::string output;  // standard output and standard error together
};

// Runs command through /bin/sh, its standard error sent to the same pipe as its standard output.
inline CommandOutcome run_command(const std::string& command) {
  CommandOutcome outcome;
  std::string with_stderr = command;
  with_stderr.append(" 2>&1");
  FILE* pipe = ::popen(with_stderr.c_str(), "r");
  if (pipe == nullptr) return outcome;
  char buffer[4096];
  std::size_t read = 0;
  while ((read = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) outcome.output.append(buffer, read);
  const int status = ::pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

// The path as one single-quoted shell word (a ' inside it written as '\''). Built by appending: GCC 12 warns
// falsely (-Wrestrict) about "'" + string + "'". Given a std::string, an unqualified call finds std::quoted by
// argument-dependent lookup: qualify it as swesph::testing::quoted.
inline std::string quoted(const std::filesystem::path& path) {
  std::string text = "'";
  for (const char c : path.string()) {
    if (c == '\'')
      text.append("'\\''");
    else
      text.push_back(c);
  }
  text.push_back('\'');
  return text;
}

// Whether the shell finds a program of this name.
inline bool has_program(const std::string& name) {
  std::string probe = "command -v ";
  probe.append(name).append(" > /dev/null 2>&1");
  return std::system(probe.c_str()) == 0;
}

// Whether the system Python (Debian's /usr/bin/python3) imports xarray and netCDF4.
inline bool python_has_xarray() {
  return std::system("/usr/bin/python3 -c 'import xarray, netCDF4' > /dev/null 2>&1") == 0;
}

// Runs work in a forked child, which work is to end with ::raise(SIGKILL) while its files are still open: no
// destructor, no nc_close, no atexit, as when a run is killed. Expects the child to die by SIGKILL; its failures
// are fatal, so call it inside ASSERT_NO_FATAL_FAILURE.
inline void run_in_child_until_sigkill(const std::function<void()>& work) {
  const pid_t child = ::fork();
  ASSERT_NE(child, -1);
  if (child == 0) {
    try {
      work();
    } catch (...) {
    }
    ::_exit(1);
  }
  int wait_status = 0;
  ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(wait_status)) << "the child failed before it could be killed";
  EXPECT_EQ(WTERMSIG(wait_status), SIGKILL);
}

}  // namespace swesph::testing
