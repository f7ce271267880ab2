// prismesh — symmetry planes.
#include "core/symmetry_plane.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace prismesh {

std::string SymmetryPlane::name() const {
  std::ostringstream o;
  o.precision(12);
  o << static_cast<char>('x' + axis) << "=" << value;
  return o.str();
}

std::optional<SymmetryPlane> parse_symmetry_plane(const std::string& s) {
  size_t i = s.find_first_not_of(' ');
  if (i == std::string::npos || s[i] < 'x' || s[i] > 'z') return std::nullopt;
  SymmetryPlane p;
  p.axis = s[i] - 'x';
  i = s.find_first_not_of(' ', i + 1);
  if (i == std::string::npos || s[i] != '=') return std::nullopt;
  const char* begin = s.c_str() + i + 1;
  char* end = nullptr;
  p.value = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(p.value)) return std::nullopt;
  while (*end == ' ') ++end;
  if (*end) return std::nullopt;
  return p;
}

}  // namespace prismesh
