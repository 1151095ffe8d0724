// Running the exoservo binary as a user runs it, for the command-line tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace exoservo::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline CliRun run(const std::string& args) {
  // CTest runs test cases in parallel processes: each gets its own capture files.
  const std::string stem = ::testing::TempDir() + "/cli_" + std::to_string(getpid());
  const std::string out = stem + ".out";
  const std::string err = stem + ".err";
  const std::string command = std::string(EXOSERVO_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline std::string fresh_dir(const std::string& stem) {
  const std::string dir = ::testing::TempDir() + "/" + stem + "_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace exoservo::testing
