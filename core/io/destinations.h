// prismesh — the files a run will write, checked before it meshes: each one's directory exists
// and is writable, no output is a directory or a device, no two outputs (a UGRID's .mapbc
// included) are one file, and none is a file the run reads (the surface, the pipeline).
// Files are compared by resolved path and by inode, not by the strings given.
#pragma once
#include <string>
#include <vector>

namespace prismesh {

struct Destination {
  std::string path;
  std::string option;  // where it was given: "--output", "--set write.output", "p.yaml:12"
  std::string role;    // "output", "report", "mapbc of out.ugrid", ...
};

struct Source {
  std::string path;
  std::string role;  // "input surface", "pipeline"
};

// Throws InputError naming the option and the file.
void check_destinations(const std::vector<Destination>& outputs, const std::vector<Source>& inputs);

}  // namespace prismesh
