#pragma once
// Verlet pair list with a skin, stored as flat pair arrays in cache order.
//
// Every pair (i, j), i < j, closer than d + skin at build time is listed once (half list),
// grouped by i in increasing order, j increasing within a group. Pairs of two wall particles
// are left out: their forces never move anything. Built by binning into cells of side >= d +
// skin (periodic in x). The list stays valid while no particle has moved more than skin/2
// since the build (LAMMPS `neigh_modify check yes`).
//
// Beside this order the list keeps the same pairs in runs: a run is a stretch of pairs
// (i + k, j + k), k = 0 .. length-1, with one periodic image and one virial weight. In the
// crystal a run follows a lattice direction along a row (or several rows), so the runs are long
// (200-odd runs for the 12k pairs of the (100,40) crystal) and the pair loop reads both members
// with contiguous vector loads instead of gathers, and adds the pair forces back to them with
// contiguous vector adds (pair_loop.hpp). The pair loop works in run order.

#include <cstdint>
#include <vector>

#include "box.hpp"
#include "pair_search.hpp"
#include "particles.hpp"

namespace orowan::kernel {

struct NeighborList {
  double cutoff = 0.0;  // d + skin [m]
  double skin = 0.0;    // [m]

  std::vector<std::int32_t> first, second;  // i < j
  std::vector<double> shift_x;              // periodic image of j: dx = x_i - x_j - shift_x [m]
  std::vector<double> virial_weight;        // share of the pair in the mobile particles' stress:
                                            // 1 mobile-mobile, 1/2 mobile-wall
  std::vector<std::int32_t> group_begin;    // pairs of i are [group_begin[i], group_begin[i+1])
  struct Run {
    std::int64_t first = 0, second = 0;  // i and j of the run's first pair
    std::int64_t length = 0;             // pairs in the run
    std::int64_t begin = 0;              // index of its first pair in run order
    double shift_x = 0.0;                // periodic image of j, as shift_x above [m]
    double virial_weight = 0.0;          // as virial_weight above
  };
  std::vector<Run> runs;                // in order of their first pair in the list
  std::vector<std::int64_t> run_order;  // run_order[q]: list index of the q-th pair in run order
  std::vector<double> x_at_build, y_at_build;  // positions the list was built from

  std::size_t size() const { return first.size(); }

  // Rebuilds from the current positions (which the caller has wrapped into the box).
  void build(const Particles& particles, const Box& box);

  // Recomputes runs and run_order from the pair arrays (after a restore).
  void index_runs();

  // Index of pair (i, j) in the list, or -1.
  std::int64_t find(std::int32_t i, std::int32_t j) const;

 private:
  // The steps of build() after the search for close pairs (pair_search.hpp).
  void sort_into_list_order(const std::vector<FoundPair>& found, std::size_t found_count,
                            std::size_t particle_count);
  void assign_virial_weights(const Particles& particles);

  // Work arrays of build() and index_runs(), kept to avoid reallocating them at every rebuild.
  struct BuildScratch {
    CellBins bins;
    std::vector<FoundPair> found;
    std::vector<std::int32_t> fill;
    std::vector<std::size_t> run_of_pair;  // index_runs()
  };
  BuildScratch scratch_;
};

}  // namespace orowan::kernel
