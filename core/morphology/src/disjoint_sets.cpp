#include "meniscus/morphology/disjoint_sets.hpp"

#include <numeric>
#include <utility>

namespace meniscus::morphology {

DisjointSets::DisjointSets(std::size_t n) : parent_(n), set_size_(n, 1) {
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
}

std::size_t DisjointSets::find(std::size_t element) {
  while (parent_[element] != element) {
    parent_[element] = parent_[parent_[element]];
    element = parent_[element];
  }
  return element;
}

void DisjointSets::unite(std::size_t a, std::size_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (set_size_[a] < set_size_[b]) std::swap(a, b);
  parent_[b] = a;
  set_size_[a] += set_size_[b];
}

}  // namespace meniscus::morphology
