#include "core/union_find.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

using namespace spiralcool;

TEST(UnionFind, StartsWithEverySetOnItsOwn) {
  UnionFind uf(5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(uf.find(i), i);
}

TEST(UnionFind, TheLowestIdOfAJoinedSetIsItsRoot) {
  UnionFind uf(6);
  uf.unite(4, 2);
  EXPECT_EQ(uf.find(4), 2);
  uf.unite(5, 4);
  EXPECT_EQ(uf.find(5), 2);
  uf.unite(3, 5);
  EXPECT_EQ(uf.find(3), 2);
  uf.unite(5, 0);
  for (int i : {0, 2, 3, 4, 5}) EXPECT_EQ(uf.find(i), 0) << i;
  EXPECT_EQ(uf.find(1), 1);
  uf.unite(3, 3);  // joining a set with itself changes nothing
  uf.unite(2, 4);
  EXPECT_EQ(uf.find(1), 1);
  EXPECT_EQ(uf.find(4), 0);
}

TEST(UnionFind, RootsDoNotDependOnTheOrderOfTheJoins) {
  std::mt19937 rng(99);
  std::vector<std::pair<int, int>> joins;
  for (int i = 0; i < 300; ++i)
    joins.emplace_back(static_cast<int>(rng() % 500), static_cast<int>(rng() % 500));
  auto roots = [](const std::vector<std::pair<int, int>>& order) {
    UnionFind uf(500);
    for (const auto& [a, b] : order) uf.unite(a, b);
    std::vector<int> r(500);
    for (int i = 0; i < 500; ++i) r[i] = uf.find(i);
    return r;
  };
  const std::vector<int> forward = roots(joins);
  std::vector<std::pair<int, int>> backward(joins.rbegin(), joins.rend());
  for (auto& j : backward) std::swap(j.first, j.second);
  EXPECT_EQ(roots(backward), forward);
  // Each root is the smallest member of its set.
  for (int i = 0; i < 500; ++i) EXPECT_LE(forward[i], i);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(forward[forward[i]], forward[i]);
}
