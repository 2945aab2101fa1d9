#pragma once
// The pair loop's first look at a block of listed pairs: their nearest-image separations and
// whether they touch, in one loop the compiler vectorises, then the block split without a branch
// per pair into the pairs that touch, those apart that a bridge holds, and the rest. Which of
// these a listed pair is follows no pattern a branch predictor can learn (dry, about 2 in 5
// listed pairs touch; wet, about 3 in 5 touch and most others are bridges), so deciding it pair
// by pair costs a mispredicted branch about every other pair.
// The separations are those of ShearBox::minimum_image, bit for bit: the same operations as
// selects, and the rare pair that needs more than two periods in x (not met with wrapped
// positions) through minimum_image itself.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "meniscus/dem/neighbor_list.hpp"
#include "meniscus/dem/particles.hpp"
#include "meniscus/dem/shear_box.hpp"

namespace meniscus::dem {

struct PairScreen {
  static constexpr std::size_t kCapacity = 64;
  using Column = std::array<double, kCapacity>;

  std::uint32_t first_pair = 0;  // the block's first pair index k
  std::size_t size = 0;          // pairs first_pair ... first_pair + size - 1
  std::array<std::uint32_t, kCapacity> row;
  Column dx, dy, dz;  // d = r_i - r_j, nearest image
  std::array<bool, kCapacity> touching;
  // Positions in the block of the pairs that touch, of those apart held by a bridge, and of the
  // rest, each in pair order.
  std::array<std::uint8_t, kCapacity> touching_at, held_at, idle_at;
  std::size_t touching_count = 0, held_count = 0, idle_count = 0;

  Vec3 separation(std::size_t q) const { return {dx[q], dy[q], dz[q]}; }

  // Screens pairs [first, last) of rows [row_begin, ...) (at most kCapacity pairs, every one in
  // a row at or after row_begin), grain i at row_begin..., the pair's j from the list.
  [[gnu::always_inline]] void measure(const PairList& list, const Particles& grains,
                                      const ShearBox& box, std::uint32_t first, std::uint32_t last,
                                      std::uint32_t row_begin) {
    first_pair = first;
    size = last - first;
    for (std::uint32_t i = row_begin, k = first; k < last; ++i) {
      const std::uint32_t row_end = std::min(list.row_start[i + 1], last);
      for (; k < row_end; ++k) row[k - first] = i;
    }
    const double ly = box.length.y(), lx = box.length.x(), lz = box.length.z();
    const double half_x = 0.5 * lx, half_y = 0.5 * ly, half_z = 0.5 * lz;
    const double offset = box.shear_offset;
    int out_of_range = 0;  // an int and bitwise operators: no branch in the loop
    const std::size_t count = size;
    // Raw pointers, read once: the vectoriser cannot keep a vector's data pointer across the
    // stores.
    const std::uint32_t* const neighbor = list.neighbor.data() + first;
    // The positions as one array of x, y, z (Vec3 is three packed doubles, as Eigen::Map over a
    // vector of them assumes): the vectoriser gathers from a double array, not through Vec3.
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    const double* const position = grains.position.data()->data();
    const double* const radius = grains.radius.data();
#pragma omp simd reduction(| : out_of_range)
    for (std::size_t q = 0; q < count; ++q) {
      const std::uint32_t i = row[q], j = neighbor[q];
      const double* const r_i = position + 3 * std::size_t{i};
      const double* const r_j = position + 3 * std::size_t{j};
      double x = r_i[0] - r_j[0], y = r_i[1] - r_j[1], z = r_i[2] - r_j[2];
      const bool above = y > half_y, below = y < -half_y;
      x = above ? x - offset : (below ? x + offset : x);
      y = above ? y - ly : (below ? y + ly : y);
      x = x > half_x ? x - lx : x;
      x = x > half_x ? x - lx : x;
      x = x < -half_x ? x + lx : x;
      x = x < -half_x ? x + lx : x;
      out_of_range |= static_cast<int>(x > half_x) | static_cast<int>(x < -half_x);
      z = z > half_z ? z - lz : (z < -half_z ? z + lz : z);
      dx[q] = x;
      dy[q] = y;
      dz[q] = z;
      const double contact = radius[i] + radius[j];
      touching[q] = x * x + y * y + z * z < contact * contact;
    }
    if (out_of_range) remeasure_exactly(list, grains, box);
  }

  // Splits the block, branch-free, by touching[q] and, for the pairs apart, held(k): whether a
  // bridge holds pair k (a law without bridges passes none and holds no pair).
  template <class Held = std::nullptr_t>
  [[gnu::always_inline]] void split(Held&& held = nullptr) {
    std::size_t touch = 0, bridge = 0, rest = 0;
    for (std::size_t q = 0; q < size; ++q) {
      const bool touches = touching[q];
      bool holds = false;
      // `&`, not `&&`: the history is read for every pair (no branch on touches).
      if constexpr (!std::is_null_pointer_v<std::remove_cvref_t<Held>>)
        holds = held(first_pair + static_cast<std::uint32_t>(q)) & !touches;
      const auto at = static_cast<std::uint8_t>(q);
      touching_at[touch] = at;
      held_at[bridge] = at;
      idle_at[rest] = at;
      touch += touches;
      bridge += holds;
      rest += !touches && !holds;
    }
    touching_count = touch;
    held_count = bridge;
    idle_count = rest;
  }

 private:
  [[gnu::noinline]] void remeasure_exactly(const PairList& list, const Particles& grains,
                                           const ShearBox& box) {
    for (std::size_t q = 0; q < size; ++q) {
      const std::uint32_t i = row[q], j = list.neighbor[first_pair + q];
      const Vec3 d = box.minimum_image(grains.position[i] - grains.position[j]);
      dx[q] = d.x();
      dy[q] = d.y();
      dz[q] = d.z();
      const double contact = grains.radius[i] + grains.radius[j];
      touching[q] = d.squaredNorm() < contact * contact;
    }
  }
};

}  // namespace meniscus::dem
