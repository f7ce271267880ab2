// prismesh — volume mesh files, format chosen by name:
//   .ugrid (AFLR3 ASCII), .lb8.ugrid / .b8.ugrid (C binary int32 + float64, little / big
//   endian), each with a .mapbc beside it; .msh (Gmsh MSH 2.2 ASCII with physical names, what
//   OpenFOAM's gmshToFoam reads); .vtu (ParaView, raw appended binary, with cell data); .su2
//   (SU2 native ASCII, su2_file.h); .cgns (CGNS/HDF5, cgns_file.h); an OpenFOAM case's
//   constant/polyMesh directory (foam_file.h).
// Node orderings follow each format's documentation (see volume_mesh.h; UGRID pyramids and
// VTK wedges are permuted on the way out).
#pragma once
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/volume_mesh.h"

namespace prismesh {

enum class MeshFormat { ugrid_ascii, ugrid_lb8, ugrid_b8, msh, vtu, su2, cgns, foam };
// Throws InputError for an unknown extension.
MeshFormat mesh_format(const std::string& path);
// The files a write of `path` makes: itself, and a UGRID's .mapbc; a polyMesh's five.
std::vector<std::string> mesh_files(const std::string& path);
void write_mesh(const VolumeMesh& m, const std::string& path);
// The same into temporaries added to `files`, renamed into place by files.commit().
void write_mesh(const VolumeMesh& m, const std::string& path, StagedFiles& files);
// Reads .ugrid (any of the three, with its .mapbc if present) and .msh.
VolumeMesh read_mesh(const std::string& path);

}  // namespace prismesh
