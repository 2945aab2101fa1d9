#include "meniscus/dem/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "meniscus/common/error.hpp"

namespace meniscus::dem {

std::int64_t PairList::find(std::uint32_t i, std::uint32_t j) const {
  const auto begin = neighbor.begin() + row_start[i];
  const auto end = neighbor.begin() + row_start[i + 1];
  const auto it = std::lower_bound(begin, end, j);
  if (it == end || *it != j) return -1;
  return it - neighbor.begin();
}

int CellGrid::index_of(const Vec3& r) const {
  auto clampi = [](int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); };
  const int cx = clampi(static_cast<int>(r.x() / cell_size.x()), nx);
  const int cy = clampi(static_cast<int>(r.y() / cell_size.y()), ny);
  const int cz = clampi(static_cast<int>(r.z() / cell_size.z()), nz);
  return index(cx, cy, cz);
}

CellGrid make_cell_grid(const ShearBox& box, double range) {
  CellGrid grid;
  int* counts[3] = {&grid.nx, &grid.ny, &grid.nz};
  for (int a = 0; a < 3; ++a) {
    *counts[a] = static_cast<int>(std::floor(box.length[a] / range));
    if (*counts[a] < 3) {
      throw InputError("grains.count", "the cell (" + std::to_string(box.length[a]) +
                                           " m along axis " + std::to_string(a) +
                                           ") is shorter than 3 interaction ranges (" +
                                           std::to_string(range) + " m): use more grains");
    }
    grid.cell_size[a] = box.length[a] / *counts[a];
  }
  // 2 * n >= 3 * ny: at least 3/2 as many cells as along y.
  if (2 * grid.nx >= 3 * grid.ny && grid.nx >= grid.nz) {
    grid.order = {0, 1, 2};
  } else if (2 * grid.nz >= 3 * grid.ny) {
    grid.order = {2, 1, 0};
  }
  return grid;
}

std::vector<std::uint32_t> cell_order(const std::vector<Vec3>& positions, const CellGrid& grid) {
  // A counting sort by cell: stable, and linear in the grains.
  const std::size_t cell_count = static_cast<std::size_t>(grid.nx) * grid.ny * grid.nz;
  std::vector<int> cell(positions.size());
  std::vector<std::uint32_t> start(cell_count + 1, 0);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    cell[i] = grid.index_of(positions[i]);
    ++start[static_cast<std::size_t>(cell[i]) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> order(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i)
    order[start[static_cast<std::size_t>(cell[i])]++] = static_cast<std::uint32_t>(i);
  return order;
}

namespace {

// A cell near another: its index, and its y row minus the other's (beyond +-1 across the sliding
// boundary).
struct NearCell {
  int index;
  int row_gap;
};

// Cells whose grains (or their images) can lie within one cell of cell (cx, cy, cz). Rows that
// wrap in y see the other side shifted by the shear offset, which can fall between cells: there
// a window of up to four columns replaces the usual three.
// Written into `cells` (cleared first), which the caller keeps from cell to cell.
void neighbor_cells(const CellGrid& g, const ShearBox& box, int cx, int cy, int cz,
                    std::vector<NearCell>& cells) {
  cells.clear();
  for (int dy = -1; dy <= 1; ++dy) {
    int ny = cy + dy;
    double shift_cells = 0;  // x shift, in cell widths, of the images in that row
    if (ny < 0) {
      ny += g.ny;
      shift_cells = -box.shear_offset / g.cell_size.x();
    } else if (ny >= g.ny) {
      ny -= g.ny;
      shift_cells = box.shear_offset / g.cell_size.x();
    }
    int x_first = cx - 1, x_last = cx + 1;
    if (shift_cells != 0) {
      // Columns k whose image [k + s, k + 1 + s) meets [cx - 1, cx + 2).
      x_first = static_cast<int>(std::floor(cx - 2 - shift_cells)) + 1;
      x_last = static_cast<int>(std::ceil(cx + 2 - shift_cells)) - 1;
    }
    for (int dz = -1; dz <= 1; ++dz) {
      const int nz = ((cz + dz) % g.nz + g.nz) % g.nz;
      for (int x = x_first; x <= x_last; ++x) {
        const int nx = ((x % g.nx) + g.nx) % g.nx;
        cells.push_back({g.index(nx, ny, nz), cy - ny});
      }
    }
  }
  const auto by_index = [](const NearCell& a, const NearCell& b) { return a.index < b.index; };
  const auto same = [](const NearCell& a, const NearCell& b) { return a.index == b.index; };
  std::sort(cells.begin(), cells.end(), by_index);
  cells.erase(std::unique(cells.begin(), cells.end(), same), cells.end());
}

void finish_transpose(PairList& list, std::size_t n) {
  list.incoming_start.assign(n + 1, 0);
  for (std::uint32_t j : list.neighbor) ++list.incoming_start[j + 1];
  for (std::size_t i = 0; i < n; ++i) list.incoming_start[i + 1] += list.incoming_start[i];
  list.incoming_pair.resize(list.neighbor.size());
  std::vector<std::uint32_t> fill(list.incoming_start.begin(), list.incoming_start.end() - 1);
  for (std::size_t k = 0; k < list.neighbor.size(); ++k)
    list.incoming_pair[fill[list.neighbor[k]]++] = static_cast<std::uint32_t>(k);
}

// Cutoff(i, j) gives the squared centre distance below which pair (i, j) is listed.
template <typename Cutoff2>
PairList build_with_cells(const std::vector<Vec3>& positions, const ShearBox& box,
                          const CellGrid& grid, const Cutoff2& cutoff2, int threads) {
  const std::size_t n = positions.size();
  const int cell_count = grid.nx * grid.ny * grid.nz;
  // Counting sort of grains into cells.
  std::vector<std::uint32_t> cell_start(cell_count + 1, 0);
  std::vector<int> cell_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = grid.index_of(positions[i]);
    ++cell_start[cell_of[i] + 1];
  }
  for (int c = 0; c < cell_count; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<std::uint32_t> members(n);
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Each layer of cells (the cells of one line along the fastest axis, consecutive in the index)
  // lists its grains' rows one after the other, each sorted, in a buffer of its own (a vector per
  // grain would cost an allocation per grain and rebuild): the list does not depend on the
  // threads or their schedule.
  struct LayerRows {
    std::vector<std::uint32_t> grain, length, neighbor;
  };
  const std::array<int, 3> counts{grid.nx, grid.ny, grid.nz};
  const int line = counts[grid.order[2]];
  const int layers = cell_count / line;
  std::vector<LayerRows> layer_rows(static_cast<std::size_t>(layers));
#pragma omp parallel num_threads(std::max(1, threads))
  {
    std::vector<NearCell> near;
    near.reserve(48);
#pragma omp for schedule(dynamic, 2)
    for (int layer = 0; layer < layers; ++layer) {
      LayerRows& rows = layer_rows[static_cast<std::size_t>(layer)];
      std::array<int, 3> cell{};
      cell[grid.order[0]] = layer / counts[grid.order[1]];
      cell[grid.order[1]] = layer % counts[grid.order[1]];
      for (int k = 0; k < line; ++k) {
        cell[grid.order[2]] = k;
        const int c = grid.index(cell[0], cell[1], cell[2]);
        if (cell_start[c] == cell_start[c + 1]) continue;
        neighbor_cells(grid, box, cell[0], cell[1], cell[2], near);
        for (std::uint32_t a = cell_start[c]; a < cell_start[c + 1]; ++a) {
          const std::uint32_t i = members[a];
          const std::size_t row_begin = rows.neighbor.size();
          for (const NearCell& nc_near : near) {
            // Pairs across the sliding boundary belong to the grain above it (see the header);
            // the others to the lower index. Rows differ by more than one only across it.
            const int nc = nc_near.index;
            if (nc_near.row_gap < -1) continue;  // i below the boundary: the pair is in j's row
            const bool across = nc_near.row_gap > 1;
            for (std::uint32_t b = cell_start[nc]; b < cell_start[nc + 1]; ++b) {
              const std::uint32_t j = members[b];
              if (!across && j <= i) continue;
              const Vec3 d = box.minimum_image(positions[i] - positions[j]);
              if (d.squaredNorm() < cutoff2(i, j)) rows.neighbor.push_back(j);
            }
          }
          std::sort(rows.neighbor.begin() + static_cast<std::ptrdiff_t>(row_begin),
                    rows.neighbor.end());
          rows.grain.push_back(i);
          rows.length.push_back(static_cast<std::uint32_t>(rows.neighbor.size() - row_begin));
        }
      }
    }
  }

  PairList list;
  list.row_start.assign(n + 1, 0);
  for (const LayerRows& rows : layer_rows)
    for (std::size_t q = 0; q < rows.grain.size(); ++q)
      list.row_start[rows.grain[q] + 1] = rows.length[q];
  std::partial_sum(list.row_start.begin(), list.row_start.end(), list.row_start.begin());
  list.neighbor.resize(list.row_start[n]);
  for (const LayerRows& rows : layer_rows) {
    auto from = rows.neighbor.begin();
    for (std::size_t q = 0; q < rows.grain.size(); ++q) {
      std::copy(from, from + rows.length[q], list.neighbor.begin() + list.row_start[rows.grain[q]]);
      from += rows.length[q];
    }
  }
  finish_transpose(list, n);
  return list;
}

template <typename Cutoff2>
PairList build_by_all_pairs(const std::vector<Vec3>& positions, const ShearBox& box,
                            const Cutoff2& cutoff2) {
  const std::size_t n = positions.size();
  std::vector<std::vector<std::uint32_t>> rows(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3 d = box.minimum_image(positions[i] - positions[j]);
      if (!(d.squaredNorm() < cutoff2(i, j))) continue;
      // Across the sliding boundary (minimum_image wrapped y): the row of the grain above.
      const bool across = std::abs(positions[i].y() - positions[j].y()) > 0.5 * box.length.y();
      if (across && positions[j].y() > positions[i].y()) {
        rows[j].push_back(static_cast<std::uint32_t>(i));
      } else {
        rows[i].push_back(static_cast<std::uint32_t>(j));
      }
    }
  }
  PairList list;
  list.row_start.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::sort(rows[i].begin(), rows[i].end());
    list.neighbor.insert(list.neighbor.end(), rows[i].begin(), rows[i].end());
    list.row_start[i + 1] = static_cast<std::uint32_t>(list.neighbor.size());
  }
  finish_transpose(list, n);
  return list;
}

}  // namespace

PairList build_pair_list(const std::vector<Vec3>& positions, const ShearBox& box,
                         const CellGrid& grid, double range, int threads) {
  const double range2 = range * range;
  return build_with_cells(
      positions, box, grid, [range2](std::size_t, std::size_t) { return range2; }, threads);
}

PairList build_pair_list(const std::vector<Vec3>& positions, const std::vector<double>& radius,
                         const ShearBox& box, const CellGrid& grid, double gap_range, int threads) {
  return build_with_cells(
      positions, box, grid,
      [&](std::size_t i, std::size_t j) {
        return listing_cutoff2(radius[i], radius[j], gap_range);
      },
      threads);
}

PairList retain_pairs(const PairList& list, const std::vector<std::uint8_t>& keep) {
  const std::size_t n = list.grains();
  PairList kept;
  kept.row_start.assign(n + 1, 0);
  kept.neighbor.reserve(list.pairs());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k)
      if (keep[k]) kept.neighbor.push_back(list.neighbor[k]);
    kept.row_start[i + 1] = static_cast<std::uint32_t>(kept.neighbor.size());
  }
  finish_transpose(kept, n);
  return kept;
}

PairList build_pair_list_brute_force(const std::vector<Vec3>& positions, const ShearBox& box,
                                     double range) {
  const double range2 = range * range;
  return build_by_all_pairs(positions, box, [range2](std::size_t, std::size_t) { return range2; });
}

PairList build_pair_list_brute_force(const std::vector<Vec3>& positions,
                                     const std::vector<double>& radius, const ShearBox& box,
                                     double gap_range) {
  return build_by_all_pairs(positions, box, [&](std::size_t i, std::size_t j) {
    return listing_cutoff2(radius[i], radius[j], gap_range);
  });
}

}  // namespace meniscus::dem
