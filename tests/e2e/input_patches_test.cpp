// prismesh tests — the wall from several files and the types of its patches (issue 19, item 2):
// two files mesh as one wall with their patches kept apart; a half body closed by a triangulated
// symmetry plane, that patch typed symmetry, meshes as the open half does; patches typed
// farfield and inlet are the outer boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/io/surface_file.h"
#include "core/shapes/shapes.h"
#include "tests/e2e/cli.h"

namespace prismesh {
namespace {

// The default pipeline with read_surface's block replaced by `read`.
std::string pipeline(const std::string& dir, const std::string& read) {
  std::string p = testing::read_file(testing::source_dir() + "/pipelines/default.yaml");
  const size_t a = p.find("  - read_surface:"), b = p.find("  - farfield:");
  p.replace(a, b - a, "  - read_surface: " + read + "\n");
  const std::string path = dir + "/p.yaml";
  std::ofstream(path) << p;
  return path;
}

testing::Run run(const std::string& yaml, const std::string& out) {
  return testing::run_command(testing::prismesh_bin() + " run " + yaml + " --output " + out +
                              " --report " + out + ".json");
}

TEST(InputPatches, TwoFilesMeshAsOneWallWithTheirPatches) {
  const std::string dir = testing::temp_dir("two_files");
  const Triangulation s = make_shape("sphere", {{"spacing", 0.1}});
  std::vector<Vec3> moved;
  for (const Vec3& p : s.points) moved.push_back(p + Vec3(2, 0, 0));
  write_stl_ascii(dir + "/left.stl", s.points, s.tris, "left body");
  write_stl_ascii(dir + "/right.stl", moved, s.tris, "right body");
  // Both in one file, for the checks against the input.
  std::vector<Vec3> both = s.points;
  both.insert(both.end(), moved.begin(), moved.end());
  std::vector<std::array<int, 3>> tris = s.tris;
  const int n = static_cast<int>(s.points.size());
  for (const auto& t : s.tris) tris.push_back({t[0] + n, t[1] + n, t[2] + n});
  write_stl_ascii(dir + "/both.stl", both, tris, "both");
  const std::string out = dir + "/m.lb8.ugrid";
  const testing::Run r =
      run(pipeline(dir, "{input: [" + dir + "/left.stl, " + dir + "/right.stl]}"), out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::read_file(dir + "/m.mapbc"),
            "3\n1 4000 left body\n2 4000 right body\n3 5000 farfield\n");
  EXPECT_EQ(testing::run_command(testing::prismesh_bin() + " check " + out + " --surface " + dir +
                                 "/both.stl")
                .exit_code,
            0);
  if (!testing::meshcheck_bin().empty())
    EXPECT_EQ(testing::run_command(testing::meshcheck_bin() + " " + out).exit_code, 0);
  const YAML::Node rep = YAML::LoadFile(out + ".json");
  EXPECT_EQ(rep["surface"]["files"].size(), 2u);
  EXPECT_EQ(rep["surface"]["shells"].as<int>(), 2);
  // An error in the second file names it.
  std::ofstream(dir + "/bad.stl") << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n";
  const testing::Run bad =
      run(pipeline(dir, "{input: [" + dir + "/left.stl, " + dir + "/bad.stl]}"), out);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("bad.stl"), std::string::npos) << bad.err;
}

TEST(InputPatches, ASymmetryPatchClosingAHalfBodyMeshesAsTheOpenHalf) {
  const std::string dir = testing::temp_dir("symmetry_patch");
  const Triangulation h = make_shape("sphere", {{"spacing", 0.08}, {"half", 1}});
  // The disk closing it on y = 0: the points there paired by x (each ring's two ends) and
  // stitched as a strip between z < 0 and z > 0, wound out of the body (-y).
  std::vector<int> rim;
  for (size_t i = 0; i < h.points.size(); ++i)
    if (h.points[i].y() == 0) rim.push_back(static_cast<int>(i));
  std::sort(rim.begin(), rim.end(), [&](int a, int b) {
    return h.points[a].x() != h.points[b].x() ? h.points[a].x() < h.points[b].x()
                                              : h.points[a].z() < h.points[b].z();
  });
  std::vector<std::vector<int>> rows;  // by x: one point (a pole) or two
  for (int v : rim) {
    if (rows.empty() || h.points[rows.back()[0]].x() != h.points[v].x()) rows.push_back({});
    rows.back().push_back(v);
  }
  std::vector<std::array<int, 3>> disk;
  auto add = [&](int a, int b, int c) {
    const Vec3 n = (h.points[b] - h.points[a]).cross(h.points[c] - h.points[a]);
    disk.push_back(n.y() < 0 ? std::array<int, 3>{a, b, c} : std::array<int, 3>{a, c, b});
  };
  for (size_t r = 0; r + 1 < rows.size(); ++r) {
    const auto &A = rows[r], &B = rows[r + 1];
    if (A.size() == 1) {
      add(A[0], B[0], B[1]);
    } else if (B.size() == 1) {
      add(A[0], A[1], B[0]);
    } else {
      add(A[0], B[0], B[1]);
      add(A[0], B[1], A[1]);
    }
  }
  // Two solids in one ASCII STL: the body, then the plane.
  write_stl_ascii(dir + "/body.stl", h.points, h.tris, "body");
  write_stl_ascii(dir + "/plane.stl", h.points, disk, "plane");
  const std::string closed = dir + "/closed.stl";
  std::ofstream(closed) << testing::read_file(dir + "/body.stl")
                        << testing::read_file(dir + "/plane.stl");
  const std::string out = dir + "/c.lb8.ugrid";
  const testing::Run r =
      run(pipeline(dir, "{input: " + closed + ", patches: {plane: symmetry}}"), out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const testing::Run open =
      run(pipeline(dir, "{input: " + dir + "/body.stl}"), dir + "/o.lb8.ugrid");
  ASSERT_EQ(open.exit_code, 0) << open.err;
  // The same mesh as the open half's, the plane's triangles gone from the wall.
  EXPECT_EQ(testing::read_file(out), testing::read_file(dir + "/o.lb8.ugrid"));
  EXPECT_EQ(testing::read_file(dir + "/c.mapbc"),
            "3\n1 4000 body\n2 6662 symmetry_y\n3 5000 farfield\n");
  // A patch the input does not have is named with those it has.
  const testing::Run bad =
      run(pipeline(dir, "{input: " + closed + ", patches: {lid: symmetry}}"), dir + "/b.lb8.ugrid");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("patch 'lid' is not in the input (its patches: 'body', 'plane')"),
            std::string::npos)
      << bad.err;
  const testing::Run far = run(pipeline(dir, "{input: " + closed + ", patches: {plane: farfield}}"),
                               dir + "/f.lb8.ugrid");
  EXPECT_EQ(far.exit_code, 1);
  EXPECT_NE(far.err.find("an input farfield round a half model is not supported"),
            std::string::npos)
      << far.err;
}

// The box [-4, 4]^3 (moved by `shift`), its faces' triangles on x = -4 (`front`) apart.
void box_faces(std::vector<Vec3>& pts, std::vector<std::array<int, 3>>& rest,
               std::vector<std::array<int, 3>>& front, const Vec3& shift) {
  const Triangulation b = make_shape("box", {{"a", 8}, {"b", 8}, {"c", 8}, {"spacing", 1}});
  for (const Vec3& p : b.points) pts.push_back(p + shift);
  for (const auto& t : b.tris) {
    bool on = true;
    for (int v : t) on &= b.points[v].x() == -4;
    (on ? front : rest).push_back(t);
  }
}

// The input's own outer boundary: a box round a sphere, its x = -4 face an inlet. The farfield
// stage takes it in place of its own, the patches keep their names and types.
TEST(InputPatches, AnInputOuterBoundaryIsTheFarfield) {
  const std::string dir = testing::temp_dir("input_outer");
  const Triangulation s = make_shape("sphere", {{"spacing", 0.1}});
  write_stl_ascii(dir + "/body.stl", s.points, s.tris, "body");
  for (const Vec3 shift : {Vec3(0, 0, 0), Vec3(20, 0, 0)}) {
    std::vector<Vec3> pts;
    std::vector<std::array<int, 3>> rest, front;
    box_faces(pts, rest, front, shift);
    write_stl_ascii(dir + "/rest.stl", pts, rest, "outer");
    write_stl_ascii(dir + "/front.stl", pts, front, "front");
    const std::string all = dir + "/domain.stl";
    std::ofstream(all) << testing::read_file(dir + "/body.stl")
                       << testing::read_file(dir + "/rest.stl")
                       << testing::read_file(dir + "/front.stl");
    const std::string out = dir + "/d.lb8.ugrid";
    const testing::Run r =
        run(pipeline(dir, "{input: " + all + ", patches: {outer: farfield, front: inlet}}"), out);
    if (shift.x() != 0) {  // a box beside the body, not round it
      EXPECT_EQ(r.exit_code, 1);
      EXPECT_NE(r.err.find("do not enclose the wall"), std::string::npos) << r.err;
      continue;
    }
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(testing::read_file(dir + "/d.mapbc"), "3\n1 4000 body\n2 5000 outer\n3 7011 front\n");
    EXPECT_EQ(testing::run_command(testing::prismesh_bin() + " check " + out + " --surface " + dir +
                                   "/body.stl")
                  .exit_code,
              0);
    if (!testing::meshcheck_bin().empty())
      EXPECT_EQ(
          testing::run_command(testing::meshcheck_bin() + " --surface " + dir + "/body.stl " + out)
              .exit_code,
          0);
    const YAML::Node rep = YAML::LoadFile(out + ".json");
    EXPECT_EQ(rep["farfield"]["shape"].as<std::string>(), "input");
    // The domain is the box less the sphere.
    EXPECT_NEAR(rep["check"]["cell_volume"].as<double>(), 512 - 4.0 / 3 * M_PI * 0.125, 0.01);
  }
}

}  // namespace
}  // namespace prismesh
