#pragma once
// Union-find over 0..n-1 (path halving, union by size): the connected components of both the
// cluster rule (bridges joined on a grain) and the voxel labelling.
#include <cstddef>
#include <vector>

namespace meniscus::morphology {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n);
  std::size_t find(std::size_t element);
  void unite(std::size_t a, std::size_t b);
  std::size_t size() const { return parent_.size(); }

 private:
  std::vector<std::size_t> parent_;
  std::vector<std::size_t> set_size_;
};

}  // namespace meniscus::morphology
