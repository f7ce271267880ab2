// prismesh tests — running the real executable (the CLI contract) from end-to-end tests.
#pragma once
#include <string>

namespace prismesh::testing {

struct Run {
  int exit_code = -1;
  bool crashed = false;  // killed by a signal
  std::string out, err;
};

// Runs a shell command line, capturing stdout and stderr.
Run run_command(const std::string& cmd);
std::string prismesh_bin();
std::string meshcheck_bin();  // empty when ../shared is not beside the checkout
std::string shared_dir();
std::string source_dir();
// A fresh directory for one test.
std::string temp_dir(const std::string& name);
std::string read_file(const std::string& path);
bool file_exists(const std::string& path);

}  // namespace prismesh::testing
