#pragma once
// Runs the `omnitopo` binary through the shell, as a user runs it, and captures what it prints. For the tests
// that define OMNITOPO_EXE (the path of the built binary).

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace cli_run {  // not in omnitopo: the tests name their wrapper omnitopo(args)

struct CliRun {
  int exit_code = -1;  ///< -1 when the shell could not run it or it did not exit normally
  std::string output;  ///< standard output, and standard error when asked for
};

/// `omnitopo ARGS`; with_stderr folds standard error into output.
inline CliRun runOmnitopo(const std::string& args, bool with_stderr) {
  CliRun r;
  const std::string cmd = std::string("'") + OMNITOPO_EXE + "' " + args + (with_stderr ? " 2>&1" : "");
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, got);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace cli_run
