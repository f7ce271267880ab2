// prismesh — CGNS (.cgns, HDF5) through the CGNS library: one base, one unstructured zone
// "fluid"; the cells in one section per type (TETRA_4, PYRA_5, PENTA_6, HEXA_8: CGNS's node
// order is the mesh's own, as Gmsh's is), then per patch its boundary faces (TRI_3, then QUAD_4)
// in consecutive element numbers (wound into the fluid, as in the UGRID output), and a BC_t per
// patch over that range at face centres: BCWall for walls, BCFarfield for the farfield. The
// coordinates are NormalizedByUnknownDimensional lengths: the mesh is in the surface's units,
// which it does not know. CGNS names are at most 32 characters:
// longer patch names are cut.
#pragma once
#include <string>

#include "core/io/atomic_file.h"
#include "core/volume_mesh.h"

namespace prismesh {

// Throws Error naming the CGNS library's message if a call fails.
void write_cgns(const VolumeMesh& m, const std::string& path, StagedFiles& files);

}  // namespace prismesh
