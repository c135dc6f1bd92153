#pragma once
// Verlet pair list with a skin, stored as flat pair arrays in cache order.
//
// Every pair (i, j), i < j, closer than d + skin at build time is listed once (half list),
// grouped by i in increasing order, j increasing within a group. Pairs of two wall particles
// are left out: their forces never move anything. Built by binning into cells of side >= d +
// skin (periodic in x). The list stays valid while no particle has moved more than skin/2
// since the build (LAMMPS `neigh_modify check yes`).
//
// Beside the groups by first member, the list indexes every particle's pairs in which it is the
// second member (`back_begin`, `back_pairs`), so that the pair loop sums the forces on a
// particle by reading its pairs (a gather) instead of scattering each pair force to two
// particles; see pair_loop.hpp.

#include <cstdint>
#include <vector>

#include "box.hpp"
#include "particles.hpp"

namespace orowan::kernel {

struct NeighborList {
  double cutoff = 0.0;  // d + skin [m]
  double skin = 0.0;    // [m]

  // i < j. As wide as a double: the vectorised pair loop then handles four pairs per vector
  // (32-bit indices make GCC take eight, which spills registers in the frictional law).
  std::vector<std::int64_t> first, second;
  std::vector<double> shift_x;        // periodic image of j: dx = x_i - x_j - shift_x [m]
  std::vector<double> virial_weight;  // share of the pair in the mobile particles' stress:
                                      // 1 mobile-mobile, 1/2 mobile-wall
  std::vector<std::int32_t> group_begin;  // pairs of i are [group_begin[i], group_begin[i+1])
  std::vector<std::int32_t> back_begin;   // pairs with second == j are back_pairs[b] for b in
  std::vector<std::int32_t> back_pairs;   //   [back_begin[j], back_begin[j+1]), increasing
  std::vector<double> x_at_build, y_at_build;  // positions the list was built from

  std::size_t size() const { return first.size(); }

  // Rebuilds from the current positions (which the caller has wrapped into the box).
  void build(const Particles& particles, const Box& box);

  // Recomputes back_begin and back_pairs from first and second (after a restore).
  void index_second_members(std::size_t particle_count);

  // Index of pair (i, j) in the list, or -1.
  std::int64_t find(std::int64_t i, std::int64_t j) const;

 private:
  // Work arrays of build(), kept to avoid reallocating them at every rebuild.
  struct CellScratch {
    std::vector<std::int32_t> cell_start, cell_of, cell_members, fill, candidates;
    std::vector<double> cell_x, cell_y, candidate_shift;
  };
  CellScratch scratch_;
};

}  // namespace orowan::kernel
