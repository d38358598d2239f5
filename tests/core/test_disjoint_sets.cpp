// The union-find forest shared by the crack tracker and the load recorder.
#include <catch2/catch.hpp>
#include <utility>
#include <vector>

#include "core/disjoint_sets.hpp"

using namespace hlpm;

TEST_CASE("disjoint sets: the oldest node is the root, whatever the order of the unions", "[disjoint_sets]") {
  DisjointSets a, b;
  for (int i = 0; i < 6; ++i) {
    CHECK(a.add() == i);
    b.add();
  }
  std::vector<std::pair<int, int>> merges;
  const auto record = [&merges](int root, int absorbed) { merges.emplace_back(root, absorbed); };
  a.unite(4, 5, record);
  a.unite(5, 2, record);
  a.unite(1, 3, record);
  a.unite(3, 4, record);  // joins {1, 3} and {2, 4, 5}
  a.unite(2, 5, record);  // already one set: no merge
  CHECK(merges == std::vector<std::pair<int, int>>{{4, 5}, {2, 4}, {1, 3}, {1, 2}});
  b.unite(3, 1);
  b.unite(2, 5);
  b.unite(5, 4);
  b.unite(4, 1);
  for (int i = 1; i < 6; ++i) {
    CHECK(a.find(i) == 1);
    CHECK(b.find(i) == 1);
  }
  CHECK(a.find(0) == 0);
  CHECK(a.size() == 6);
}

TEST_CASE("disjoint sets: a forest read back from its parents answers the same", "[disjoint_sets]") {
  DisjointSets a;
  for (int i = 0; i < 5; ++i) a.add();
  a.unite(3, 4);
  a.unite(4, 2);
  DisjointSets b;
  b.parents() = a.parents();
  for (int i = 0; i < 5; ++i) CHECK(b.find(i) == a.find(i));
  CHECK(b.find(4) == 2);
  CHECK(b.find(0) == 0);
}
