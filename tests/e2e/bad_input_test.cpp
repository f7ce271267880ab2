// prismesh tests — bad input: a one-line error naming the problem and place, a non-zero exit,
// no output file, no crash.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "core/io/surface_file.h"
#include "core/shapes/shapes.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

using testing::run_command;

struct Case {
  std::string name;
  std::string expect;  // substring of the error line
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<Case> {};

void write_text(const std::string& path, const std::string& s) {
  std::ofstream(path, std::ios::binary) << s;
}

// Writes the input of one case; returns the extra command-line arguments.
std::string make_case(const std::string& name, const std::string& dir, std::string& input) {
  Triangulation s = make_shape("sphere", {{"spacing", 0.12}});
  input = dir + "/in.stl";
  auto stl = [&](const Triangulation& t) { write_stl_ascii(input, t.points, t.tris, "body"); };
  if (name == "empty_file")
    write_text(input, "");
  else if (name == "garbage_bytes") {
    std::mt19937 rng(3);
    std::string g(3000, '\0');
    for (auto& c : g) c = static_cast<char>(rng());
    write_text(input, g);
  } else if (name == "truncated_binary_stl") {
    write_stl_binary(input, s.points, s.tris);
    std::string d = testing::read_file(input);
    write_text(input, d.substr(0, d.size() - 30));
  } else if (name == "open_surface") {
    s.tris.pop_back();
    stl(s);
  } else if (name == "non_manifold_edge") {
    s.points.push_back(Vec3(1, 1, 1));
    s.tris.push_back({s.tris[0][0], s.tris[0][1], static_cast<int>(s.points.size()) - 1});
    stl(s);
  } else if (name == "inconsistent_orientation") {
    std::swap(s.tris[10][1], s.tris[10][2]);
    stl(s);
  } else if (name == "zero_area_triangle") {
    s.points.push_back(0.5 * (s.points[s.tris[4][0]] + s.points[s.tris[4][1]]));
    s.tris.push_back({s.tris[4][0], static_cast<int>(s.points.size()) - 1, s.tris[4][1]});
    stl(s);
  } else if (name == "intersecting_shells") {
    Triangulation b = s;
    const int off = static_cast<int>(s.points.size());
    for (auto p : b.points) s.points.push_back(p + Vec3(0.4, 0.1, 0));
    for (auto t : b.tris) s.tris.push_back({t[0] + off, t[1] + off, t[2] + off});
    stl(s);
  } else if (name == "nan_coordinates") {
    stl(s);
    std::string d = testing::read_file(input);
    auto at = d.find("vertex ", d.find("vertex ") + 1);
    d.replace(at, 7, "vertex nan ");
    write_text(input, d);
  } else if (name == "missing_input_file") {
    input = dir + "/does_not_exist.stl";
  } else {
    stl(s);
    const std::string yaml = dir + "/p.yaml";
    const std::string tail = "  - normals\n  - layers\n  - farfield\n  - tetgen_fill\n  - write\n";
    if (name == "unknown_stage")
      write_text(yaml, "stages:\n  - read_surface: {}\n  - blend_everything: {}\n" + tail);
    else if (name == "unknown_key")
      write_text(yaml,
                 "stages:\n  - read_surface: {}\n  - classify:\n      ridge_angel: 30\n" + tail);
    else if (name == "negative_h1")
      return "--set layers.h1=-1e-4";
    else if (name == "bad_value_type")
      return "--set farfield.D=far";
    else if (name == "h1_below_precision")
      return "--set layers.h1=1e-300";
    else if (name == "layers_beyond_farfield")
      return "--set layers.N=500";  // r = 1.2: H = 6e36
    else if (name == "farfield_beyond_precision")
      return "--set farfield.D=1e12";
    else if (name == "layer_ids_overflow") {  // 2.5 billion prisms: refused before any is made
      const Triangulation fine = make_shape("sphere", {{"radius", 1}, {"spacing", 0.01}});
      write_stl_binary(input, fine.points, fine.tris);
      return "--set layers.N=10000 --set layers.r=1.0001";
    }
    return "PIPELINE=" + yaml;
  }
  return "";
}

TEST_P(BadInput, OneLineErrorNonZeroExitNoOutput) {
  const Case& c = GetParam();
  const std::string dir = testing::temp_dir("bad_" + c.name);
  std::string input;
  std::string extra = make_case(c.name, dir, input);
  std::string pipeline = testing::source_dir() + "/pipelines/default.yaml";
  if (extra.rfind("PIPELINE=", 0) == 0) {
    pipeline = extra.substr(9);
    extra.clear();
  }
  const std::string out = dir + "/out.lb8.ugrid";
  testing::Run r = run_command(testing::prismesh_bin() + " run " + pipeline + " --input " + input +
                               " --output " + out + " " + extra);
  EXPECT_FALSE(r.crashed) << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // The last stderr line is the error; it is one line and names the problem.
  std::string err = r.err;
  while (!err.empty() && err.back() == '\n') err.pop_back();
  const std::string last = err.substr(err.find_last_of('\n') + 1);
  EXPECT_EQ(last.rfind("prismesh: error: ", 0), 0u) << r.err;
  EXPECT_NE(last.find(c.expect), std::string::npos) << last;
  EXPECT_FALSE(testing::file_exists(out));
  EXPECT_FALSE(testing::file_exists(dir + "/out.mapbc"));
}

INSTANTIATE_TEST_SUITE_P(
    Foundation, BadInput,
    ::testing::Values(
        Case{"empty_file", "in.stl: empty file"},
        Case{"garbage_bytes", "truncated or corrupt binary STL"},
        Case{"truncated_binary_stl", "truncated or corrupt binary STL: header says"},
        Case{"open_surface", "surface is open: 3 boundary edges"},
        Case{"non_manifold_edge", "non-manifold edge"},
        Case{"inconsistent_orientation", "inconsistent orientation"},
        Case{"zero_area_triangle", "zero-area (degenerate) triangle"},
        Case{"intersecting_shells", "shells 1 and 2 intersect"},
        Case{"nan_coordinates", "non-finite (NaN or infinite) vertex coordinate"},
        Case{"missing_input_file", "cannot open surface file"},
        Case{"unknown_stage",
             "p.yaml:3: unknown stage 'blend_everything' (valid: blends, classify, collisions"},
        Case{"unknown_key", "p.yaml:4: unknown key 'ridge_angel' for stage 'classify'"},
        Case{"negative_h1", "--set layers.h1: layers.h1 must be positive, got -1e-4"},
        Case{"bad_value_type", "--set farfield.D: farfield.D must be a number, got 'far'"},
        Case{"h1_below_precision", "layers: h1 = 1e-300 is below double precision"},
        Case{"layers_beyond_farfield",
             "r = 1.2, N = 500 give a total height H = 1.94802e+36, beyond the farfield box"},
        Case{"farfield_beyond_precision",
             "TetGen cannot tell points that close apart in double precision; lower farfield.D"},
        Case{"layer_ids_overflow", "more than a mesh's 32-bit ids number: lower N"}),
    [](const auto& info) { return info.param.name; });

// Files are written beside the final check and renamed together: an output that cannot be
// written leaves none of the others behind, nor any temporary.
TEST(Cli, AnUnwritableOutputWritesNoneOfTheOutputs) {
  const std::string dir = testing::temp_dir("bad_unwritable_output");
  const std::string input = dir + "/in.stl";
  Triangulation s = make_shape("sphere", {{"spacing", 0.12}});
  write_stl_ascii(input, s.points, s.tris, "body");
  const std::string good = dir + "/a.msh", bad = dir + "/missing_dir/b.lb8.ugrid";
  testing::Run r = run_command(testing::prismesh_bin() + " run " + testing::source_dir() +
                               "/pipelines/default.yaml --input " + input +
                               " --set write.output=[" + good + "," + bad + "]");
  EXPECT_FALSE(r.crashed) << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("prismesh: error: " + bad + ": cannot open for writing"), std::string::npos)
      << r.err;
  EXPECT_FALSE(testing::file_exists(good));
  const testing::Run ls = run_command("ls -A " + dir);
  EXPECT_EQ(ls.out, "in.stl\n");
}

TEST(Cli, ListHelpVersionAndUnknownCommand) {
  testing::Run l = run_command(testing::prismesh_bin() + " list");
  EXPECT_EQ(l.exit_code, 0);
  for (const char* s : {"read_surface", "classify", "normals", "layers", "farfield", "tetgen_fill",
                        "write", "report"})
    EXPECT_NE(l.out.find(s), std::string::npos) << s;
  EXPECT_NE(l.out.find("plugins/layers/layers.cpp:"), std::string::npos) << l.out;
  for (const char* t :
       {"convex_convex_ridge/fan", "convex_convex_ridge/single_hex", "convex_cusp/wedge",
        "complex_corner/ridge_pairs", "non_lipschitz/shared_fan", "pure_convex_corner/centroid_cap",
        "concave_concave_ridge/single_normal"})
    EXPECT_NE(l.out.find(t), std::string::npos) << t;
  EXPECT_EQ(l.out.find("node classes without a template"), std::string::npos)
      << "every class has one";
  EXPECT_EQ(run_command(testing::prismesh_bin() + " --help").exit_code, 0);
  testing::Run v = run_command(testing::prismesh_bin() + " --version");
  EXPECT_EQ(v.out.rfind("prismesh ", 0), 0u);
  EXPECT_EQ(run_command(testing::prismesh_bin() + " frobnicate").exit_code, 2);
  testing::Run c = run_command(testing::prismesh_bin() + " check /nonexistent.msh");
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.err.find("cannot open mesh file"), std::string::npos);
}

TEST(Cli, CheckRejectsABrokenMesh) {
  const std::string dir = testing::temp_dir("broken_mesh");
  // One tet listed with a face missing: an open boundary.
  write_text(dir + "/m.ugrid",
             "4 3 0 1 0 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
             "1 2 3\n1 4 2\n2 4 3\n1 1 1\n1 2 3 4\n");
  testing::Run r = run_command(testing::prismesh_bin() + " check " + dir + "/m.ugrid");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("INVALID"), std::string::npos);
}

}  // namespace
}  // namespace prismesh
