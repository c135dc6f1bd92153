#pragma once
// Verlet pair list with a skin, stored as flat pair arrays in cache order.
//
// Every pair (i, j), i < j, closer than d + skin at build time is listed once (half list),
// grouped by i in increasing order, j increasing within a group. Pairs of two wall particles
// are left out: their forces never move anything. Built by binning into cells of side >= d +
// skin (periodic in x). The list stays valid while no particle has moved more than skin/2
// since the build (LAMMPS `neigh_modify check yes`).

#include <cstdint>
#include <vector>

#include "box.hpp"
#include "particles.hpp"

namespace orowan::kernel {

struct NeighborList {
  double cutoff = 0.0;  // d + skin [m]
  double skin = 0.0;    // [m]

  std::vector<std::int32_t> first, second;  // i < j
  std::vector<double> shift_x;        // periodic image of j: dx = x_i - x_j - shift_x [m]
  std::vector<double> virial_weight;  // share of the pair in the mobile particles' stress:
                                      // 1 mobile-mobile, 1/2 mobile-wall
  std::vector<std::int32_t> group_begin;  // pairs of i are [group_begin[i], group_begin[i+1])
  std::vector<double> x_at_build, y_at_build;  // positions the list was built from

  std::size_t size() const { return first.size(); }

  // Rebuilds from the current positions (which the caller has wrapped into the box).
  void build(const Particles& particles, const Box& box);

  // Index of pair (i, j) in the list, or -1.
  std::int64_t find(std::int32_t i, std::int32_t j) const;
};

}  // namespace orowan::kernel
