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

YAML::Node mesh_and_check(const std::string& stl, const std::string& out, bool one_patch,
                          const std::string& extra) {
  return mesh_and_check_with(source_dir() + "/pipelines/default.yaml", stl, out, one_patch, extra);
}

YAML::Node mesh_and_check_with(const std::string& pipeline, const std::string& stl,
                               const std::string& out, bool one_patch, const std::string& extra) {
  Run r = run_command(prismesh_bin() + " run " + pipeline + " --input " + stl + " --output " + out +
                      " --report " + out + ".json " + extra);
  EXPECT_EQ(r.exit_code, 0) << stl << ": " << r.err.substr(r.err.rfind('\n', r.err.size() - 2));
  if (r.exit_code) return YAML::Node();
  Run own = run_command(prismesh_bin() + " check " + out + " --surface " + stl);
  EXPECT_EQ(own.exit_code, 0) << own.out;
  if (!meshcheck_bin().empty()) {
    Run mc = run_command(meshcheck_bin() + (one_patch ? " --surface " + stl : "") + " " + out);
    EXPECT_EQ(mc.exit_code, 0) << mc.out;
  }
  return YAML::LoadFile(out + ".json");
}

}  // namespace prismesh::testing
