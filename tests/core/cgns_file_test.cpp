// prismesh tests — the .cgns writer, read back through the CGNS library: one zone, a section
// per cell type whose connectivity is the mesh's (1-based), every cell's volume positive by the
// CGNS SIDS element faces (each listed with its normal out of the element), and one BC per patch
// of the right type over exactly its boundary faces' element range.
#include "core/io/cgns_file.h"

#include <cgnslib.h>
#include <gtest/gtest.h>

#include <map>

#include "core/io/mesh_file.h"
#include "tests/fixtures/volume_fixture.h"

namespace prismesh {
namespace {

// SIDS 3.4, "Unstructured Grid Element Numbering Conventions": faces by 1-based local nodes,
// normals out of the element.
const std::map<int, std::vector<std::vector<int>>>& sids_faces() {
  static const std::map<int, std::vector<std::vector<int>>> f = {
      {CGNS_ENUMV(TETRA_4), {{1, 3, 2}, {1, 2, 4}, {2, 3, 4}, {3, 1, 4}}},
      {CGNS_ENUMV(PYRA_5), {{1, 4, 3, 2}, {1, 2, 5}, {2, 3, 5}, {3, 4, 5}, {4, 1, 5}}},
      {CGNS_ENUMV(PENTA_6), {{1, 2, 5, 4}, {2, 3, 6, 5}, {3, 1, 4, 6}, {1, 3, 2}, {4, 5, 6}}},
      {CGNS_ENUMV(HEXA_8),
       {{1, 4, 3, 2}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {1, 5, 8, 4}, {5, 6, 7, 8}}}};
  return f;
}

double sids_volume(const std::vector<Vec3>& p, int type, const cgsize_t* v) {
  double vol = 0;
  for (const auto& face : sids_faces().at(type)) {
    Vec3 c = Vec3::Zero();
    for (int k : face) c += p[v[k - 1] - 1] / face.size();
    for (size_t k = 0; k < face.size(); ++k)
      vol += c.dot(p[v[face[k] - 1] - 1].cross(p[v[face[(k + 1) % face.size()] - 1] - 1])) / 6;
  }
  return vol;
}

TEST(CgnsFile, CellsPositiveBySidsAndOneBcPerPatch) {
  VolumeMesh m = testing::every_cell_type();
  m.tags = {{1, "body", BoundaryKind::wall}};
  const std::string path = ::testing::TempDir() + "/every_type.cgns";
  write_mesh(m, path);
  int fn = 0;
  ASSERT_EQ(cg_open(path.c_str(), CG_MODE_READ, &fn), CG_OK) << cg_get_error();
  char name[33];
  cgsize_t size[3];
  ASSERT_EQ(cg_zone_read(fn, 1, 1, name, size), CG_OK);
  EXPECT_EQ(size[0], static_cast<cgsize_t>(m.points.size()));
  EXPECT_EQ(size[1], static_cast<cgsize_t>(m.cell_count()));
  std::vector<Vec3> p(m.points.size());
  std::vector<double> x(p.size());
  cgsize_t one = 1, np = size[0];
  for (int d = 0; d < 3; ++d) {
    const char* coord[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    ASSERT_EQ(cg_coord_read(fn, 1, 1, coord[d], CGNS_ENUMV(RealDouble), &one, &np, x.data()),
              CG_OK);
    for (size_t i = 0; i < p.size(); ++i) p[i][d] = x[i];
  }
  int sections = 0;
  ASSERT_EQ(cg_nsections(fn, 1, 1, &sections), CG_OK);
  std::map<int, long> cells;
  cgsize_t boundary_first = 0, boundary_last = -1;
  for (int s = 1; s <= sections; ++s) {
    CGNS_ENUMT(ElementType_t) type;
    cgsize_t first, last;
    int bound, parent;
    ASSERT_EQ(cg_section_read(fn, 1, 1, s, name, &type, &first, &last, &bound, &parent), CG_OK);
    int per = 0;
    ASSERT_EQ(cg_npe(type, &per), CG_OK);
    std::vector<cgsize_t> conn((last - first + 1) * per);
    ASSERT_EQ(cg_elements_read(fn, 1, 1, s, conn.data(), nullptr), CG_OK);
    if (type == CGNS_ENUMV(TRI_3) || type == CGNS_ENUMV(QUAD_4)) {
      if (boundary_last < boundary_first) boundary_first = first;
      boundary_last = last;
      continue;
    }
    for (size_t i = 0; i < conn.size(); i += per) {
      EXPECT_GT(sids_volume(p, type, conn.data() + i), 0) << name;
      ++cells[type];
    }
  }
  EXPECT_EQ(cells[CGNS_ENUMV(TETRA_4)], static_cast<long>(m.tets.size()));
  EXPECT_EQ(cells[CGNS_ENUMV(PYRA_5)], 1);
  EXPECT_EQ(cells[CGNS_ENUMV(PENTA_6)], 2);
  EXPECT_EQ(cells[CGNS_ENUMV(HEXA_8)], 1);
  EXPECT_EQ(boundary_last - boundary_first + 1,
            static_cast<cgsize_t>(m.tris.size() + m.quads.size()));
  int bcs = 0;
  ASSERT_EQ(cg_nbocos(fn, 1, 1, &bcs), CG_OK);
  ASSERT_EQ(bcs, 1);
  CGNS_ENUMT(BCType_t) bc_type;
  CGNS_ENUMT(PointSetType_t) set;
  cgsize_t points, normals;
  int index[3], list_flag, datasets;
  CGNS_ENUMT(DataType_t) normal_type;
  ASSERT_EQ(cg_boco_info(fn, 1, 1, 1, name, &bc_type, &set, &points, index, &list_flag,
                         &normal_type, &datasets),
            CG_OK);
  EXPECT_STREQ(name, "body");
  EXPECT_EQ(bc_type, CGNS_ENUMV(BCWall));
  ASSERT_EQ(set, CGNS_ENUMV(PointRange));
  cgsize_t range[2];
  ASSERT_EQ(cg_boco_read(fn, 1, 1, 1, range, &normals), CG_OK);
  EXPECT_EQ(range[0], boundary_first);
  EXPECT_EQ(range[1], boundary_last);
  cg_close(fn);
}

}  // namespace
}  // namespace prismesh
