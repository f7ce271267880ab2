// prismesh tests — the readers' fuzz test, in process (so the sanitizer build sees every read):
// each reader's valid seed file mutated a fixed number of times (tests/fixtures/mutate.h), each
// mutant read and, when it reads, checked as prismesh would check it. The only way out of a
// reader is a value or an InputError naming the file; no other exception, no signal, and the
// process's memory stays bounded (a header's count is checked before it is allocated).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <fstream>

#include "core/errors.h"
#include "core/io/mesh_file.h"
#include "core/io/surface_file.h"
#include "core/mesh_check.h"
#include "core/pipeline.h"
#include "plugins/read_surface/surface_checks.h"
#include "tests/fixtures/mutate.h"

namespace prismesh {
namespace {

constexpr int mutants_per_seed = 250;

std::string default_pipeline() {
  std::ifstream in(std::string(PRISMESH_SOURCE_DIR) + "/pipelines/default.yaml");
  return {std::istreambuf_iterator<char>(in), {}};
}

double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024;
}

void write(const std::string& path, const std::string& data) {
  std::ofstream(path, std::ios::binary) << data;
}

// Reads `path` as prismesh would; returns what escaped, or "" for a value or a proper error.
std::string escaped(const std::string& name, const std::string& path, const std::string& data,
                    const std::vector<std::string>& named) {
  try {
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0) {
      Pipeline::parse(data, path);
    } else if (name.find(".ugrid") != std::string::npos || name.find(".msh") != std::string::npos) {
      check_mesh(read_mesh(path));
    } else {
      check_surface(read_surface_file(path), SurfaceCheckOptions{});
    }
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& n : named)
      if (what.find(n) != std::string::npos) return "";
    return "an error not naming the file: " + what;
  } catch (const std::exception& e) {
    return std::string("an exception other than InputError: ") + e.what();
  }
  return "";
}

}  // namespace

TEST(ReadersFuzz, EveryMutantReadsOrFailsNamingTheFile) {
  const std::string dir = ::testing::TempDir();
  const double start_mb = peak_mb();
  for (const testing::Seed& seed : testing::seed_files(default_pipeline())) {
    const std::string path = dir + "/fuzz_" + seed.name;
    const std::string companion = dir + "/fuzz_" + seed.companion_name;
    int failures = 0;
    for (int k = 0; k < mutants_per_seed && failures < 3; ++k) {
      // Odd mutants of a UGRID spoil its .mapbc instead.
      const bool spoil_companion = !seed.companion.empty() && k % 2 == 1;
      const std::string mutant =
          spoil_companion ? seed.data : testing::mutate(seed.data, seed.text, k);
      write(path, mutant);
      if (!seed.companion.empty())
        write(companion,
              spoil_companion ? testing::mutate(seed.companion, true, k) : seed.companion);
      const std::string what = escaped(seed.name, path, mutant, {path, companion});
      if (!what.empty()) {
        ++failures;
        ADD_FAILURE() << seed.name << " mutant " << k << ": " << what;
      }
    }
    EXPECT_LT(peak_mb() - start_mb, 512) << seed.name << ": memory grew with a mutant's counts";
  }
}

}  // namespace prismesh
