#pragma once
// Upkeep of the Verlet list: whether the drift since the last build may have brought a pair
// within range unseen (rebuild_due), and the rebuild: grains reordered by cell for memory
// locality, the new list, and each pair's history carried over by pair identity. With bridges,
// a pair farther apart than the skin is kept only while its bridge holds (keep_reachable).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "integrator.hpp"
#include "meniscus/dem/neighbor_list.hpp"
#include "meniscus/dem/params.hpp"
#include "meniscus/dem/particles.hpp"
#include "pair_force.hpp"
#include "pair_state.hpp"

namespace meniscus::dem {

// What the drift did to the list's margin, read without writing (every thread of a team asks).
struct DriftStats {
  double max_displacement = 0;    // largest fluctuation displacement since the build [m]
  double affine_since_build = 0;  // accumulated |G| dt since the build
};

template <EffectSet E>
class ListUpkeep {
 public:
  // `gap_range`: the range beyond contact that the effects need (interaction_range).
  ListUpkeep(const EngineParams& params, double gap_range)
      : skin_(params.integration.skin_m),
        gap_range_(gap_range),
        threads_(std::max(1, params.integration.threads)) {}

  const PairList& list() const { return list_; }
  PairList& list() { return list_; }
  const std::vector<PairHistory<E>>& history() const { return history_; }
  std::vector<PairHistory<E>>& history() { return history_; }
  DriftRecord& drift() { return drift_; }

  // The listing range for the largest grain radius r_max: both grains' radii, the effects' gap
  // range and the skin.
  void set_largest_radius(double r_max) { list_range_ = 2 * r_max + gap_range_ + skin_; }
  // Displacement and per-chunk arrays for n grains (a loaded checkpoint keeps its displacements).
  void size_for(std::size_t n) {
    drift_.displacement.resize(n, Vec3::Zero());
    drift_.chunk_max_d2.resize(chunk_count(n), 0.0);
  }

  DriftStats drift_stats(const ShearBox& box, double dt) const {
    double max_d2 = 0;
    for (double d2 : drift_.chunk_max_d2) max_d2 = std::max(max_d2, d2);
    return {std::sqrt(max_d2),
            affine_since_build_ +
                (std::abs(box.shear_rate) + box.strain_rate.cwiseAbs().maxCoeff()) * dt};
  }
  void commit(const DriftStats& stats) {
    max_displacement_ = stats.max_displacement;
    affine_since_build_ = stats.affine_since_build;
  }
  // A pair's distance changes by at most |D_i| + |D_j| (fluctuations) plus the affine stretch
  // of its separation (< list range): beyond the skin the list may miss a pair.
  bool rebuild_due(const DriftStats& s) const {
    return 2 * s.max_displacement + s.affine_since_build * list_range_ >= skin_;
  }

  // Reorders the grains by cell, lists their pairs and carries each pair's history over.
  void rebuild(Particles& grains, const ShearBox& box) {
    const CellGrid grid = make_cell_grid(box, list_range_);
    const std::vector<std::uint32_t> order = cell_order(grains.position, grid);
    auto permute = [&order](auto& v) {
      auto copy = v;
      for (std::size_t i = 0; i < order.size(); ++i) v[i] = copy[order[i]];
    };
    for_each_grain_array(grains, permute);

    // Each pair at its own range (r_i + r_j + gap range): the cells are sized for the largest.
    PairList next =
        build_pair_list(grains.position, grains.radius, box, grid, gap_range_ + skin_, threads_);
    std::vector<PairHistory<E>> carried(next.pairs());
    const std::size_t n = grains.size();
    if (!list_.neighbor.empty()) {
#pragma omp parallel for schedule(static) num_threads(threads_)
      for (std::size_t i = 0; i < n; ++i) {
        for (std::uint32_t k = next.row_start[i]; k < next.row_start[i + 1]; ++k) {
          // The pair (a, b) in the old indices, in a's row or, seen from b, in b's.
          const std::uint32_t a = order[i], b = order[next.neighbor[k]];
          if (const std::int64_t old = list_.find(a, b); old >= 0) {
            carried[k] = history_[old];
          } else if (const std::int64_t flipped = list_.find(b, a); flipped >= 0) {
            carried[k] = history_[flipped];
            carried[k].flip();
          }
        }
      }
    }
    if constexpr (kHoldsApart<E>) keep_reachable(grains, box, next, carried);
    list_ = std::move(next);
    history_ = std::move(carried);
    std::fill(drift_.displacement.begin(), drift_.displacement.end(), Vec3::Zero());
    max_displacement_ = 0;
    affine_since_build_ = 0;
  }

  // The list's part of a checkpoint, in file order.
  template <class Self, class Visit>
  static void for_each_checkpoint_field(Self& self, Visit&& visit) {
    visit(self.list_.row_start);
    visit(self.list_.neighbor);
    visit(self.list_.incoming_start);
    visit(self.list_.incoming_pair);
    visit(self.history_);
    visit(self.drift_.displacement);
    visit(self.max_displacement_);
    visit(self.affine_since_build_);
  }

 private:
  // A bridge forms only at contact, so an unbonded pair whose gap exceeds the skin cannot
  // interact before the next build (the dry list's argument): only the bonded pairs need the
  // effects' longer range. Dropping the others leaves every interacting pair in its order, so
  // the forces are summed as before, bit for bit, and fewer idle pairs are walked.
  void keep_reachable(const Particles& grains, const ShearBox& box, PairList& list,
                      std::vector<PairHistory<E>>& history) const {
    std::vector<std::uint8_t> keep(list.pairs(), 1);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < grains.size(); ++i) {
      for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
        const std::uint32_t j = list.neighbor[k];
        const bool near = box.minimum_image(grains.position[i] - grains.position[j]).squaredNorm() <
                          listing_cutoff2(grains.radius[i], grains.radius[j], skin_);
        keep[k] = near || held_apart<E>(history[k]);
        if (keep[k]) history[kept++] = history[k];
      }
    }
    history.resize(kept);
    list = retain_pairs(list, keep);
  }

  double skin_;
  double gap_range_;
  int threads_;
  double list_range_ = 0;
  PairList list_;
  std::vector<PairHistory<E>> history_;
  DriftRecord drift_;
  double max_displacement_ = 0;
  double affine_since_build_ = 0;  // accumulated |G| dt since the last build
};

}  // namespace meniscus::dem
