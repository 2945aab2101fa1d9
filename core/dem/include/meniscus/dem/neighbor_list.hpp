#pragma once
// Verlet list with a skin, built from a cell list that is exact across the sliding (Lees-Edwards)
// boundary at any accumulated strain. Half list: each pair is stored once, in the row of its
// lower index, except the pairs across the sliding boundary (their y separation wraps), which are
// stored in the row of the grain above (larger y). With grains sorted by cell (the slowest axis of
// the cell index: y, or a much longer axis), threads that own consecutive rows then each own a
// slab across that axis and read its two neighbouring slabs' edges. Rows are
// sorted by neighbour. A transposed index lets each grain gather the pairs where it is the second
// member, so forces are summed in a fixed order whatever the number of threads.
#include <array>
#include <cstdint>
#include <vector>

#include "meniscus/dem/shear_box.hpp"
#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

struct PairList {
  std::vector<std::uint32_t> row_start;       // size n + 1
  std::vector<std::uint32_t> neighbor;        // j of each pair, ascending within a row
  std::vector<std::uint32_t> incoming_start;  // size n + 1: pairs in which grain j is second
  std::vector<std::uint32_t> incoming_pair;   // pair indices, ascending
  std::size_t pairs() const { return neighbor.size(); }
  std::size_t grains() const { return row_start.empty() ? 0 : row_start.size() - 1; }
  // Index of the pair listed in row i with neighbour j, or -1 when there is none.
  std::int64_t find(std::uint32_t i, std::uint32_t j) const;
};

// Cell grid over the box: at least 3 cells per direction, each no smaller than `range`.
struct CellGrid {
  int nx = 0, ny = 0, nz = 0;
  Vec3 cell_size{0, 0, 0};
  // The axes from the slowest-varying in the cell index to the fastest: y, z, x, unless the box
  // has at least 3/2 as many cells along x (or z) as along y, when that axis comes first. Threads
  // own slabs across the slowest axis: across the longest one their borders are smallest (a
  // margin, so that a cell compressed in y keeps its order).
  std::array<int, 3> order{1, 2, 0};

  int index_of(const Vec3& r) const;
  // The index of cell (cx, cy, cz), each within [0, n).
  int index(int cx, int cy, int cz) const {
    const std::array<int, 3> c{cx, cy, cz}, n{nx, ny, nz};
    return (c[order[0]] * n[order[1]] + c[order[1]]) * n[order[2]] + c[order[2]];
  }
};

// Throws meniscus::InputError when the box is too small for the range (fewer than 3 cells).
CellGrid make_cell_grid(const ShearBox& box, double range);

// Grain order sorted by cell (stable: by index within a cell), for memory locality of the pair
// loop.
std::vector<std::uint32_t> cell_order(const std::vector<Vec3>& positions, const CellGrid& grid);

// All pairs closer than `range` (centre distance), found through the cell grid, on `threads`
// threads (the same list for any number).
PairList build_pair_list(const std::vector<Vec3>& positions, const ShearBox& box,
                         const CellGrid& grid, double range, int threads = 1);

// The squared centre distance below which grains of radii r_i and r_j are within `gap_range` of
// touching: the engine's listing test.
inline double listing_cutoff2(double r_i, double r_j, double gap_range) {
  const double c = r_i + r_j + gap_range;
  return c * c;
}

// Pairs whose surfaces are closer than `gap_range`: centre distance < r_i + r_j + gap_range, as
// the engine lists them (a pair of small grains is not kept at the range of two large ones).
// The grid's cells must be no smaller than 2 max(r) + gap_range.
PairList build_pair_list(const std::vector<Vec3>& positions, const std::vector<double>& radius,
                         const ShearBox& box, const CellGrid& grid, double gap_range,
                         int threads = 1);

// The pairs k of `list` with keep[k] != 0, in the same order, with the transposed index rebuilt.
PairList retain_pairs(const PairList& list, const std::vector<std::uint8_t>& keep);

// References for tests: the same lists by testing every pair.
PairList build_pair_list_brute_force(const std::vector<Vec3>& positions, const ShearBox& box,
                                     double range);
PairList build_pair_list_brute_force(const std::vector<Vec3>& positions,
                                     const std::vector<double>& radius, const ShearBox& box,
                                     double gap_range);

}  // namespace meniscus::dem
