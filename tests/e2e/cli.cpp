// prismesh tests — CLI helpers.
#include "tests/e2e/cli.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace prismesh::testing {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

Run run_command(const std::string& cmd) {
  static int counter = 0;
  const std::string base =
      ::testing::TempDir() + "/cmd" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string full = "(" + cmd + ") >" + base + ".out 2>" + base + ".err </dev/null";
  const int status = std::system(full.c_str());
  Run r;
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
    r.crashed = r.exit_code >= 128;  // the shell reports a signal as 128 + n
  } else {
    r.crashed = true;
  }
  r.out = read_file(base + ".out");
  r.err = read_file(base + ".err");
  return r;
}

std::string prismesh_bin() { return PRISMESH_BIN; }
std::string meshcheck_bin() { return MESHCHECK_BIN; }
std::string shared_dir() { return PRISMESH_SHARED_DIR; }
std::string source_dir() { return PRISMESH_SOURCE_DIR; }

std::string temp_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/prismesh_" + name;
  std::system(("rm -rf '" + d + "' && mkdir -p '" + d + "'").c_str());
  return d;
}

}  // namespace prismesh::testing
