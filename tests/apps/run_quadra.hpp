#pragma once
// Runs the real `quadra` executable as a process, for the command-line tests.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace quadra::test {

/// Exit status and captured output of one run.
struct RunResult {
  int status = -1;  ///< exit code, or -1 if the process did not exit normally
  std::string out, err;
};

/// Whole content of a file ("" if missing).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `quadra ARGS` (ARGS already shell-quoted) with stdout and stderr captured to files.
inline RunResult run_quadra(const std::string& args) {
  static int counter = 0;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string base = ::testing::TempDir() + "quadra_run_" + info->test_suite_name() + "_" +
                           info->name() + "_" + std::to_string(counter++);
  const std::string cmd =
      std::string("'") + QUADRA_EXE + "' " + args + " >'" + base + ".out' 2>'" + base + ".err'";
  const int raw = std::system(cmd.c_str());
  RunResult run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = slurp(base + ".out");
  run.err = slurp(base + ".err");
  return run;
}

}  // namespace quadra::test
