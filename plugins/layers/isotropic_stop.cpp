// prismesh — the isotropy stop.
#include "plugins/layers/isotropic_stop.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace prismesh {

double median_edge_length(const SurfaceMesh& m) {
  std::vector<double> len;
  len.reserve(m.n_edges());
  for (auto e : m.edges()) len.push_back(m.calc_edge_length(e));
  if (len.empty()) return 0;
  std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
  return len[len.size() / 2];
}

int isotropic_layers(double h1, double r, double edge) {
  if (!(h1 < edge)) return 1;
  const double n = 1 + std::ceil(std::log(edge / h1) / std::log(r) - 1e-12);
  return static_cast<int>(std::clamp(n, 1.0, 10000.0));
}

}  // namespace prismesh
