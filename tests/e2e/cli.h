// prismesh tests — running the real executable (the CLI contract) from end-to-end tests.
#pragma once
#include <yaml-cpp/yaml.h>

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
// Meshes `stl` with the default pipeline plus `extra` (e.g. "--set a.b=c"), checks the mesh by
// `prismesh check --surface` and by meshcheck (--surface too when `one_patch`: meshcheck
// compares one wall tag with the input) and returns the report, or a null node if it failed.
YAML::Node mesh_and_check(const std::string& stl, const std::string& out, bool one_patch,
                          const std::string& extra = "");
// The same with another pipeline file.
YAML::Node mesh_and_check_with(const std::string& pipeline, const std::string& stl,
                               const std::string& out, bool one_patch,
                               const std::string& extra = "");

}  // namespace prismesh::testing
