// prismesh tests — bad input: a one-line error naming the problem and place, a non-zero exit,
// no output file, no crash.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <random>

#include "core/io/surface_file.h"
#include "core/node_class.h"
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
  } else if (name.rfind("half_", 0) == 0) {  // a half sphere, open on y = 0
    Triangulation h = make_shape("sphere", {{"spacing", 0.12}, {"half", 1}});
    if (name == "half_crossing_plane")  // a point off the boundary pushed across the plane
      for (auto& p : h.points)
        if (p.y() > 0) {
          p.y() = -0.01;
          break;
        }
    stl(h);
    if (name == "half_off_plane") return "--set read_surface.symmetry=y=0.1";
    if (name == "half_refused") return "--set read_surface.symmetry=none";
  } else if (name == "symmetry_on_closed") {
    stl(s);
    return "--set read_surface.symmetry=y=0";
  } else if (name == "symmetry_bad_value") {
    stl(s);
    return "--set read_surface.symmetry=w=3";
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
  } else if (name == "ply_nan_index") {
    input = dir + "/in.ply";
    write_text(input,
               "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
               "property float z\nelement face 4\nproperty list uchar float vertex_indices\n"
               "end_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 nan\n3 0 1 3\n3 0 3 2\n"
               "3 1 2 3\n");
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
    else if (name == "farfield_edge_tiny")
      return "--set farfield.L=1e-12";  // ceil(size / L) overflowed an int: TetGen grew for ever
    else if (name == "height_unreachable")
      return "--set layers.H=1e308";  // gave N = 1, exit 0
    else if (name == "ratio_below_one")
      return "--set layers.r=0.5";  // gave N = 1, exit 0
    else if (name == "farfield_box_overflow")
      return "--set farfield.D=1e308";
    else if (name == "chord_far_from_wall")
      return "--set read_surface.chord=1e300";
    else if (name == "reference_far_from_wall")
      return "--set read_surface.reference_length=1e-300";
    else if (name == "reference_length_twice")
      return "--set read_surface.reference_length=1 --set read_surface.chord=2";
    else if (name == "fill_beyond_memory")
      return "--set farfield.D=400 --set tetgen_fill.grading=0.003";  // a shell of 0.65 at 173
    else if (name == "duplicate_key")
      write_text(
          yaml,
          "stages:\n  - read_surface: {}\n  - classify: {ridge_angle: 20, ridge_angle: 40}\n" +
              tail);
    else if (name == "duplicate_stage")
      write_text(yaml, "stages:\n  - read_surface: {}\n  - classify\n  - classify\n" + tail);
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
        Case{"half_off_plane", "is not on the symmetry plane y=0.1"},
        Case{"half_refused", "surface is open: "},
        Case{"half_crossing_plane", "triangle crosses the symmetry plane y=0"},
        Case{"symmetry_on_closed", "symmetry y=0 is given but the surface is closed"},
        Case{"symmetry_bad_value", "'w=3' is not x=V, y=V, z=V, auto or none"},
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
        Case{"layer_ids_overflow", "more than a mesh's 32-bit ids number: lower N"},
        Case{"ply_nan_index", "in.ply:14: PLY face 0 vertex_indices must be an integer, got 'nan'"},
        Case{"farfield_edge_tiny", "farfield: L = 1e-12 is too small for the box"},
        Case{"height_unreachable", "give an infinite total height (r^N overflows)"},
        Case{"ratio_below_one", "layers: layers growing by r = 0.5 from h1 = 0.0001 never reach H"},
        Case{"farfield_box_overflow",
             "farfield: D = 1e+308 reference lengths of 1 puts the box beyond double"},
        Case{"chord_far_from_wall",
             "--set read_surface.chord: read_surface.chord = 1e+300 is 1e+300 "
             "times the wall's largest extent"},
        Case{"reference_far_from_wall",
             "--set read_surface.reference_length: read_surface.reference_length = 1e-300 is "
             "1e-300 times the wall's largest extent"},
        Case{"reference_length_twice",
             "--set read_surface.chord: read_surface.chord and reference_length both give the "
             "reference length: give one"},
        Case{"fill_beyond_memory", "tetgen_fill: the inviscid fill would need some"},
        Case{"duplicate_key", "p.yaml:3: duplicate key 'ridge_angle' (first at line 3)"},
        Case{"duplicate_stage", "p.yaml:4: stage 'classify' appears twice (first at line 3)"}),
    [](const auto& info) { return info.param.name; });

// An output that cannot be written is found before meshing starts; none of the others is
// written, nor any temporary.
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
  EXPECT_NE(r.err.find("prismesh: error: --set write.output: " + bad + ": cannot write into " +
                       dir + "/missing_dir (No such file or directory)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(testing::file_exists(good));
  const testing::Run ls = run_command("ls -A " + dir);
  EXPECT_EQ(ls.out, "in.stl\n");
}

// The readers of `check`, `slice` and the inputs of `run`: the defects of the hostile-input
// campaign, each with its message.
TEST(Cli, HostileFilesGetOneLineNamingTheFile) {
  const std::string dir = testing::temp_dir("hostile_files");
  auto last_line = [](const testing::Run& r) {
    std::string err = r.err;
    while (!err.empty() && err.back() == '\n') err.pop_back();
    return err.substr(err.find_last_of('\n') + 1);
  };
  auto expect = [&](const std::string& cmd, const std::string& message) {
    const testing::Run r = run_command(testing::prismesh_bin() + " " + cmd);
    EXPECT_FALSE(r.crashed) << cmd << "\n" << r.err;
    EXPECT_EQ(r.exit_code, 1) << cmd << "\n" << r.err;
    EXPECT_EQ(last_line(r), "prismesh: error: " + message) << cmd;
  };
  const std::int32_t header[7] = {50000000, 0, 0, 0, 0, 0, 0};
  write_text(dir + "/big.lb8.ugrid", std::string(reinterpret_cast<const char*>(header), 28));
  expect("check " + dir + "/big.lb8.ugrid",
         dir +
             "/big.lb8.ugrid: UGRID header declares 50000000 nodes, 0 + 0 boundary faces and 0 "
             "cells, at least 1200000000 bytes; the file has 0 after it: truncated or corrupt");
  write_text(dir + "/garbage.msh", "hello world\n");
  expect("check " + dir + "/garbage.msh",
         dir + "/garbage.msh: not a Gmsh MSH file (it does not begin with $MeshFormat)");
  write_text(dir + "/neg.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n-1\n");
  expect("check " + dir + "/neg.msh",
         dir + "/neg.msh:5: node count -1 is out of range (0 to 2147483647)");
  // The NaN index crashed `check --surface` too.
  write_text(dir + "/nan.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
             "property float z\nelement face 1\nproperty list uchar float vertex_indices\n"
             "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 nan\n");
  write_text(dir + "/m.ugrid",
             "4 4 0 1 0 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 3 2\n1 2 4\n2 3 4\n"
             "1 4 3\n1\n1\n1\n1\n1 2 3 4\n");
  expect("check " + dir + "/m.ugrid --surface " + dir + "/nan.ply",
         dir + "/nan.ply:13: PLY face 0 vertex_indices must be an integer, got 'nan'");
  // /dev/zero read for ever as an input or a pipeline.
  ASSERT_EQ(
      run_command("ln -sf /dev/zero " + dir + "/zero.stl && ln -sf /dev/zero " + dir + "/zero.yaml")
          .exit_code,
      0);
  expect("run " + testing::source_dir() + "/pipelines/default.yaml --input " + dir + "/zero.stl",
         dir + "/zero.stl: is a device or socket, not a surface file");
  expect("run " + dir + "/zero.yaml",
         dir + "/zero.yaml: is a device or socket, not a pipeline file");
  // Control bytes of a file are shown escaped, never printed raw.
  write_text(dir + "/ctl.obj", "v 0 0 0\n\x01\x1b[2J x\n");
  const testing::Run ctl = run_command(testing::prismesh_bin() + " run " + testing::source_dir() +
                                       "/pipelines/default.yaml --input " + dir + "/ctl.obj");
  EXPECT_EQ(last_line(ctl),
            "prismesh: error: " + dir + "/ctl.obj:2: unexpected '\\x01\\x1b[2J' in OBJ");
  EXPECT_EQ(ctl.err.find('\x1b'), std::string::npos);
}

TEST(Cli, ShapeAndSliceRefuseWhatTheyCannotDo) {
  const std::string dir = testing::temp_dir("shape_slice");
  auto error = [](const std::string& cmd) {
    const testing::Run r = run_command(testing::prismesh_bin() + " " + cmd);
    EXPECT_EQ(r.exit_code, 1) << cmd;
    return r.err;
  };
  EXPECT_NE(error("shape sphere spacing=0.1 spacing=0.2 --output " + dir + "/s.stl")
                .find("spacing=0.2: key given twice"),
            std::string::npos);
  EXPECT_NE(error("shape sphere radus=1 --output " + dir + "/s.stl")
                .find("radus: unknown key for shape 'sphere' (valid: radius, spacing)"),
            std::string::npos);
  EXPECT_NE(error("shape sphere spacing=1e-5 --output " + dir + "/s.stl")
                .find("sphere: would have some 6.28e+10 triangles"),
            std::string::npos);
  EXPECT_FALSE(testing::file_exists(dir + "/s.stl"));
  ASSERT_EQ(
      run_command(testing::prismesh_bin() + " shape sphere spacing=0.2 --output " + dir + "/s.stl")
          .exit_code,
      0);
  EXPECT_NE(error("slice " + dir + "/m.msh --plane z=0 --output " + dir + "/cut.png")
                .find("cut.png: slice output must be .svg (it writes SVG)"),
            std::string::npos);
  EXPECT_NE(
      error("slice " + dir + "/m.msh --plane z=0 --window 0,1,0,1junk --output " + dir + "/cut.svg")
          .find("--window 0,1,0,1junk: expected four finite numbers"),
      std::string::npos);
  EXPECT_NE(error("slice " + dir + "/m.msh --plane z=0x --output " + dir + "/cut.svg")
                .find("--plane z=0x: value must be a finite number"),
            std::string::npos);
}

TEST(Cli, ListHelpVersionAndUnknownCommand) {
  testing::Run l = run_command(testing::prismesh_bin() + " list");
  EXPECT_EQ(l.exit_code, 0);
  for (const char* s : {"read_surface", "classify", "normals", "layers", "farfield", "tetgen_fill",
                        "write", "report"})
    EXPECT_NE(l.out.find(s), std::string::npos) << s;
  EXPECT_NE(l.out.find("plugins/layers/layers.cpp:"), std::string::npos) << l.out;
  // Every node class has a default template, listed with its source file.
  for (int c = 0; c < node_class_count; ++c) {
    const std::string cls = std::string("\n  ") + name(static_cast<NodeClass>(c)) + "/";
    size_t at = l.out.find(cls);
    bool has_default = false;
    for (; at != std::string::npos; at = l.out.find(cls, at + 1)) {
      const std::string line = l.out.substr(at + 1, l.out.find('\n', at + 1) - at - 1);
      EXPECT_NE(line.find("[plugins/blend/"), std::string::npos) << line;
      has_default |= line.find(" * ") != std::string::npos;
    }
    EXPECT_TRUE(has_default) << cls;
  }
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

// `prismesh list` gives each stage's parameters as its code declares them: every key of the
// default pipeline is listed under its stage, with its default and the values it takes.
TEST(Cli, ListGivesEveryStageParameter) {
  const std::string out = run_command(testing::prismesh_bin() + " list").out;
  auto block = [&](const std::string& stage) {  // the stage's line and its parameter lines
    const size_t at = out.find("\n  " + stage + " ");
    if (at == std::string::npos) return std::string();
    size_t end = out.find('\n', at + 1);
    while (end != std::string::npos && out.compare(end, 7, "\n      ") == 0)
      end = out.find('\n', end + 1);
    return out.substr(at, end - at);
  };
  const YAML::Node pipeline = YAML::LoadFile(testing::source_dir() + "/pipelines/default.yaml");
  for (const auto& st : pipeline["stages"]) {
    // A stage is a name or a one-entry map of its name to its keys (the keys rebound, not
    // assigned: assigning a yaml-cpp node overwrites the node it refers to).
    std::string stage;
    YAML::Node keys;
    if (st.IsMap()) {
      const auto it = st.begin();
      stage = it->first.as<std::string>();
      keys.reset(it->second);
    } else {
      stage = st.as<std::string>();
    }
    const std::string b = block(stage);
    ASSERT_FALSE(b.empty()) << stage;
    if (!keys.IsMap()) continue;
    for (const auto& kv : keys)
      EXPECT_NE(b.find("\n      " + kv.first.as<std::string>() + " = "), std::string::npos)
          << stage << "." << kv.first.as<std::string>() << " not listed in\n"
          << b;
  }
  const std::string layers = block("layers");
  EXPECT_NE(layers.find("stretch = 2: "), std::string::npos) << layers;
  EXPECT_NE(layers.find("must be between 1 and 10"), std::string::npos) << layers;
  EXPECT_NE(layers.find("reduce = ratio: "), std::string::npos) << layers;
  EXPECT_NE(layers.find("one of ratio, scale"), std::string::npos) << layers;
  EXPECT_NE(block("collisions").find("rounds = 60: "), std::string::npos);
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
