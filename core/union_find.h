#pragma once
/// \file union_find.h
/// Disjoint sets over 0 … n−1 with path halving. The lower id of two joined sets becomes the root,
/// so roots — and whatever is numbered by them — do not depend on the order of the joins.

#include <algorithm>
#include <numeric>
#include <vector>

namespace spiralcool {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace spiralcool
