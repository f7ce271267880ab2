// prismesh tests — the readers' fuzz test through the real executable: a few mutants of every
// seed file (tests/fixtures/mutate.h) given to `prismesh run` (surfaces, pipelines) and
// `prismesh check` (meshes) under a time limit and, outside the sanitizer build, a memory limit.
// Each run exits 0, or 1 with one `prismesh: error:` line naming the file; none is killed by a
// signal, none times out, and a failed run writes nothing.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/e2e/cli.h"
#include "tests/fixtures/mutate.h"

namespace prismesh {
namespace {

constexpr int mutants_per_seed = 10;

void write(const std::string& path, const std::string& data) {
  std::ofstream(path, std::ios::binary) << data;
}

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

}  // namespace

TEST(FuzzCli, EveryMutantExitsCleanly) {
  const std::string dir = testing::temp_dir("fuzz_cli");
  std::ifstream in(testing::source_dir() + "/pipelines/default.yaml");
  const std::string pipeline{std::istreambuf_iterator<char>(in), {}};
  // The surface a mutated pipeline meshes: coarse, so one that still parses runs in a second.
  const std::string body = dir + "/body.stl";
  ASSERT_EQ(
      testing::run_command(testing::prismesh_bin() + " shape sphere spacing=0.35 --output " + body)
          .exit_code,
      0);
  write(dir + "/read.yaml", "stages:\n  - read_surface\n");
#ifdef PRISMESH_SANITIZE
  const std::string limits = "";  // the sanitizers reserve terabytes of address space
#else
  const std::string limits = "ulimit -v 4000000; ";
#endif
  const std::vector<testing::Seed> seeds = testing::seed_files(pipeline);
  ASSERT_EQ(seeds.size(), 12u);  // every reader's formats
  for (const testing::Seed& seed : seeds) {
    for (int k = 0; k < mutants_per_seed; ++k) {
      const std::string work = testing::temp_dir("fuzz_cli_run");
      const std::string file = work + "/" + seed.name;
      write(file, testing::mutate(seed.data, seed.text, 1000 + k));
      if (!seed.companion.empty()) write(work + "/" + seed.companion_name, seed.companion);
      std::string cmd;
      if (ends_with(seed.name, ".yaml"))
        cmd = "run " + file + " --input " + body + " --output out.msh";
      else if (ends_with(seed.name, ".ugrid") || ends_with(seed.name, ".msh"))
        cmd = "check " + file;
      else
        cmd = "run " + dir + "/read.yaml --input " + file;
      const std::string before = testing::run_command("ls -A " + work).out;
      const testing::Run r = testing::run_command("cd " + work + " && " + limits + "timeout 60 " +
                                                  testing::prismesh_bin() + " " + cmd);
      const std::string what = seed.name + " mutant " + std::to_string(1000 + k) + ": ";
      EXPECT_FALSE(r.crashed) << what << "killed by a signal\n" << r.err;
      EXPECT_NE(r.exit_code, 124) << what << "timed out";
      // check exits 1 for a mesh it reads and finds invalid; its error line is then absent.
      const bool invalid_mesh =
          cmd.rfind("check", 0) == 0 && r.out.find("INVALID") != std::string::npos;
      if (r.exit_code == 0 || invalid_mesh) continue;
      EXPECT_EQ(r.exit_code, 1) << what << r.err;
      std::string err = r.err;
      while (!err.empty() && err.back() == '\n') err.pop_back();
      const std::string last = err.substr(err.find_last_of('\n') + 1);
      EXPECT_EQ(last.rfind("prismesh: error: ", 0), 0u) << what << r.err;
      EXPECT_NE(last.find(seed.name), std::string::npos)
          << what << "the error names no file: " << last;
      EXPECT_EQ(testing::run_command("ls -A " + work).out, before) << what << "a failed run wrote";
    }
  }
}

}  // namespace prismesh
