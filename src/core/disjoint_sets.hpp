#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace hlpm {

// A union-find forest over nodes numbered in the order they were added. Of two roots the older
// node stays the root: a set's root is its oldest node (where a crack started), and the forest
// does not depend on the order of a union's arguments, on hashing or on threads.
class DisjointSets {
 public:
  // A new set of one node; returns the node.
  int add() {
    const int node = static_cast<int>(parent_.size());
    parent_.push_back(node);
    return node;
  }
  std::size_t size() const { return parent_.size(); }

  // The root of a's set. Path halving shortens the forest as it reads it; the roots, and so
  // every answer, stay the same.
  int find(int a) const {
    while (parent_[index(a)] != a) {
      parent_[index(a)] = parent_[index(parent_[index(a)])];
      a = parent_[index(a)];
    }
    return a;
  }

  // Joins the sets of a and b. When they were two, on_merge(root, absorbed) is called with the
  // root that stays and the one that joins it, for the caller to merge what it keeps per set.
  template <class OnMerge>
  void unite(int a, int b, OnMerge&& on_merge) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent_[index(b)] = a;
    on_merge(a, b);
  }
  void unite(int a, int b) {
    unite(a, b, [](int, int) {});
  }

  // The forest as it stands, for a checkpoint, and back.
  const std::vector<std::int32_t>& parents() const { return parent_; }
  std::vector<std::int32_t>& parents() { return parent_; }

 private:
  static std::size_t index(int a) { return static_cast<std::size_t>(a); }
  mutable std::vector<std::int32_t> parent_;
};

}  // namespace hlpm
