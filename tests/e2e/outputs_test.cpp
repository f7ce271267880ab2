// prismesh tests — a run's outputs: every destination checked before meshing, all written or
// none, the files a run reads never overwritten, and an interrupted run leaving no temporary.
// Each case keeps a file at the output's name first and checks it is untouched by a failed run.
#include <gtest/gtest.h>

#include <fstream>

#include "core/io/surface_file.h"
#include "core/shapes/shapes.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

using testing::run_command;

struct Fixture {
  std::string dir, input, pipeline;
};

Fixture fixture(const std::string& name) {
  Fixture f;
  f.dir = testing::temp_dir("outputs_" + name);
  f.input = f.dir + "/in.stl";
  const Triangulation s = make_shape("sphere", {{"spacing", 0.12}});
  write_stl_ascii(f.input, s.points, s.tris, "body");
  f.pipeline = f.dir + "/p.yaml";
  std::ifstream in(testing::source_dir() + "/pipelines/default.yaml");
  std::ofstream(f.pipeline) << in.rdbuf();
  return f;
}

testing::Run run(const Fixture& f, const std::string& args) {
  return run_command("cd " + f.dir + " && " + testing::prismesh_bin() + " run " + f.pipeline +
                     " --input " + f.input + " " + args);
}

// The error is the one line, and it came before any stage ran.
void expect_refused_up_front(const testing::Run& r, const std::string& expect) {
  EXPECT_FALSE(r.crashed) << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.find("[1/"), std::string::npos) << "refused after meshing began:\n" << r.err;
  EXPECT_NE(r.err.find("prismesh: error: " + expect), std::string::npos) << r.err;
}

}  // namespace

TEST(Outputs, ADestinationThatCannotBeWrittenChangesNothing) {
  const Fixture f = fixture("all_or_none");
  std::ofstream(f.dir + "/keep.msh") << "keep";
  ASSERT_EQ(run_command("mkdir " + f.dir + "/a_directory.vtu").exit_code, 0);
  expect_refused_up_front(run(f, "--set write.output=[keep.msh,a_directory.vtu]"),
                          "--set write.output: a_directory.vtu: is a directory");
  EXPECT_EQ(testing::read_file(f.dir + "/keep.msh"), "keep");
  expect_refused_up_front(run(f, "--set write.output=[t.msh,t.msh]"),
                          "--set write.output: t.msh: the mesh is also the mesh (t.msh, --set "
                          "write.output)");
  expect_refused_up_front(run(f, "--set write.output=[s.ugrid,s.lb8.ugrid]"),
                          "--set write.output: s.mapbc: the boundary-condition file of "
                          "s.lb8.ugrid is also the boundary-condition file of s.ugrid");
  expect_refused_up_front(run(f, "--output keep.msh --report missing/r.json"),
                          "--report: missing/r.json: cannot write into missing (No such file or "
                          "directory)");
  EXPECT_EQ(testing::read_file(f.dir + "/keep.msh"), "keep");
  EXPECT_EQ(run_command("ls -A " + f.dir).out, "a_directory.vtu\nin.stl\nkeep.msh\np.yaml\n");
}

// A report or output at the name of a file the run reads would replace it (exit 0, the STL
// gone): refused by inode and resolved path, whatever the spelling.
TEST(Outputs, NoOutputIsAFileTheRunReads) {
  const Fixture f = fixture("inputs");
  const std::string stl = testing::read_file(f.input);
  expect_refused_up_front(run(f, "--report ./in.stl"),
                          "--report: ./in.stl: the report would overwrite the input surface");
  expect_refused_up_front(run(f, "--report p.yaml"),
                          "--report: p.yaml: the report would overwrite the pipeline");
  expect_refused_up_front(run(f, "--output m.msh --report m.msh"),
                          "--report: m.msh: the report is also the mesh (m.msh, --output)");
  EXPECT_EQ(testing::read_file(f.input), stl);
  EXPECT_EQ(run_command("ls -A " + f.dir).out, "in.stl\np.yaml\n");
}

// The mesh and the report are renamed together when the run is done; the temporary names are
// short, so a final name near NAME_MAX still works.
TEST(Outputs, MeshAndReportAppearTogetherUnderLongNames) {
  const Fixture f = fixture("long");
  const std::string name = std::string(245, 'm') + ".lb8.ugrid";  // 255 bytes with its .mapbc
  const testing::Run r = run(f, "--output " + name + " --report r.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote r.json"), std::string::npos) << r.err;
  EXPECT_EQ(run_command("ls -A " + f.dir).out, "in.stl\n" + std::string(245, 'm') + ".lb8.ugrid\n" +
                                                   std::string(245, 'm') +
                                                   ".mapbc\np.yaml\nr.json\n");
}

// The same run written as .msh and .su2 at once: the SU2 file has every cell and point of the
// mesh (the Gmsh file's counts), and one marker per patch whose faces are the boundary's.
TEST(Outputs, Su2HasTheMeshesCellsAndPatches) {
  const Fixture f = fixture("su2");
  const testing::Run r = run(f, "--set write.output=[m.msh,m.su2] --report r.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node rep = YAML::LoadFile(f.dir + "/r.json");
  const std::string su2 = testing::read_file(f.dir + "/m.su2");
  auto value = [&](const std::string& key, size_t from = 0) {
    const size_t at = su2.find(key, from);
    EXPECT_NE(at, std::string::npos) << key;
    return at == std::string::npos ? -1L : std::stol(su2.substr(at + key.size()));
  };
  EXPECT_EQ(value("\nNELEM= "), rep["counts"]["elements"].as<long>());
  EXPECT_EQ(value("\nNPOIN= "), rep["counts"]["vertices"].as<long>());
  EXPECT_EQ(value("\nNMARK= "), 2);
  const size_t wall = su2.find("MARKER_TAG= body\n"), far = su2.find("MARKER_TAG= farfield\n");
  ASSERT_NE(wall, std::string::npos);
  ASSERT_NE(far, std::string::npos);
  EXPECT_EQ(value("MARKER_ELEMS= ", wall), rep["counts"]["wall_triangles"].as<long>());
  EXPECT_GT(value("MARKER_ELEMS= ", far), 0);
  // This sphere's cut plane holds body points a few 1e-18 off it: with rounded orientations the
  // walk for the face's targets circled there for 40 s; with exact ones no query is left over.
  EXPECT_EQ(rep["fill"]["cut_planes"].as<long>(), 1);
  EXPECT_EQ(rep["fill"]["cut_target_scans"].as<long>(), 0);
}

// SIGTERM while the files are being written: no temporary is left, the previous output stays.
// The signal races the run's end (a temporary seen just before the renames, the run gone when
// the signal is sent): then the outputs are whole and new, and the case is tried again.
TEST(Outputs, AnInterruptedRunLeavesNoTemporary) {
  const Fixture f = fixture("signal");
  const Triangulation s = make_shape("sphere", {{"spacing", 0.03}});
  write_stl_binary(f.input, s.points, s.tris);
  bool interrupted = false;
  for (int attempt = 0; attempt < 5 && !interrupted; ++attempt) {
    run_command("rm -f " + f.dir + "/m.vtu " + f.dir + "/m_boundary.vtu");
    std::ofstream(f.dir + "/m.ugrid") << "previous";
    // Polls for a temporary and sends SIGTERM as soon as one exists.
    const testing::Run r = run_command(
        "cd " + f.dir + " && (" + testing::prismesh_bin() + " run " + f.pipeline + " --input " +
        f.input +
        " --set write.output=[m.ugrid,m.vtu] & pid=$!; "
        "while kill -0 $pid 2>/dev/null && ! ls .prismesh-* >/dev/null 2>&1; do sleep 0.002; "
        "done; kill -TERM $pid 2>/dev/null && echo sent; wait $pid; echo status $?)");
    interrupted =
        r.out.find("sent") != std::string::npos && r.out.find("status 143") != std::string::npos;
    if (interrupted) {
      EXPECT_EQ(run_command("ls -A " + f.dir).out, "in.stl\nm.ugrid\np.yaml\n");
      EXPECT_EQ(testing::read_file(f.dir + "/m.ugrid"), "previous");
    } else {  // the run finished first: everything new, nothing half-done
      EXPECT_NE(r.out.find("status 0"), std::string::npos) << r.out;
      EXPECT_EQ(run_command("ls -A " + f.dir).out,
                "in.stl\nm.mapbc\nm.ugrid\nm.vtu\nm_boundary.vtu\np.yaml\n");
    }
  }
  EXPECT_TRUE(interrupted) << "five runs ended before the signal reached them";
}

}  // namespace prismesh
