// prismesh — union-find with path halving (shells of a surface, chains of blended edges).
#pragma once
#include <numeric>
#include <vector>

namespace prismesh {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace prismesh
