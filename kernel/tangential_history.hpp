#pragma once
// Mindlin tangential displacement of every listed pair, aligned with the neighbour list.
//
// Created (zero) at first touch, zeroed at separation by the contact law, and carried over
// from the old list to the new one at every rebuild, so contacts keep their history across
// rebuilds. Stored for pair (i, j), i < j, as the displacement of i relative to j; the pair's
// reverse view is its negative (antisymmetry is structural: there is one record per pair).
// Frictionless runs allocate none of it.

#include <algorithm>
#include <cstdint>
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
  // Both lists group the pairs by i with j increasing, so each group is merged in one pass.
  void carry_over(const NeighborList& old_list, const NeighborList& new_list) {
    std::vector<double> new_x(new_list.size(), 0.0), new_y(new_list.size(), 0.0);
    const std::size_t groups =
        std::min(old_list.group_begin.size(), new_list.group_begin.size()) - 1;
    for (std::size_t i = 0; i < groups; ++i) {
      std::int32_t q = new_list.group_begin[i];
      const std::int32_t q_end = new_list.group_begin[i + 1];
      for (std::int32_t p = old_list.group_begin[i]; p < old_list.group_begin[i + 1]; ++p) {
        const std::int64_t j = old_list.second[p];
        while (q < q_end && new_list.second[q] < j) ++q;
        if (q == q_end) break;
        if (new_list.second[q] == j) {
          new_x[q] = x[p];
          new_y[q] = y[p];
        }
      }
    }
    x.swap(new_x);
    y.swap(new_y);
  }
};

}  // namespace orowan::kernel
