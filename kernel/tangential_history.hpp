#pragma once
// Mindlin tangential displacement of every listed pair, aligned with the neighbour list.
//
// Created (zero) at first touch, zeroed at separation by the contact law, and carried over
// from the old list to the new one at every rebuild, so contacts keep their history across
// rebuilds. Stored for pair (i, j), i < j, as the displacement of i relative to j; the pair's
// reverse view is its negative (antisymmetry is structural: there is one record per pair).
// Frictionless runs allocate none of it.

#include <vector>

#include "neighbor_list.hpp"

namespace orowan::kernel {

struct TangentialHistory {
  std::vector<double> x, y;  // h [m], one entry per pair of the current list

  void resize_for(const NeighborList& list) {
    x.assign(list.size(), 0.0);
    y.assign(list.size(), 0.0);
  }

  // Re-indexes the history from `old_list` onto `new_list`; pairs new to the list start at 0.
  void carry_over(const NeighborList& old_list, const NeighborList& new_list) {
    std::vector<double> new_x(new_list.size(), 0.0), new_y(new_list.size(), 0.0);
    for (std::size_t p = 0; p < old_list.size(); ++p) {
      if (x[p] == 0.0 && y[p] == 0.0) continue;
      const std::int64_t q = new_list.find(old_list.first[p], old_list.second[p]);
      if (q >= 0) {
        new_x[q] = x[p];
        new_y[q] = y[p];
      }
    }
    x.swap(new_x);
    y.swap(new_y);
  }
};

}  // namespace orowan::kernel
