#pragma once
// Mindlin tangential displacement of every listed pair, aligned with the neighbour list.
//
// Created (zero) at first touch, zeroed at separation by the contact law, and carried over
// from the old list to the new one at every rebuild, so contacts keep their history across
// rebuilds. Stored for pair (i, j), i < j, as the displacement of i relative to j; the pair's
// reverse view is its negative (antisymmetry is structural: there is one record per pair).
// Frictionless runs allocate none of it.

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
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
        old_list.group_begin.empty() || new_list.group_begin.empty()
            ? 0
            : std::min(old_list.group_begin.size(), new_list.group_begin.size()) - 1;
    for (std::size_t i = 0; i < groups; ++i) {
      std::int32_t q = new_list.group_begin[i];
      const std::int32_t q_end = new_list.group_begin[i + 1];
      for (std::int32_t p = old_list.group_begin[i]; p < old_list.group_begin[i + 1]; ++p) {
        const std::int32_t j = old_list.second[p];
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

  // The same history in the run order of `list` (the order the pair loop works in), and back.
  // An empty history (frictionless run) stays empty.
  void to_run_order(const NeighborList& list, TangentialHistory& run_ordered) const {
    permute(list, x, y, run_ordered.x, run_ordered.y, /*to_run_order=*/true);
  }
  void from_run_order(const NeighborList& list, const TangentialHistory& run_ordered) {
    permute(list, run_ordered.x, run_ordered.y, x, y, /*to_run_order=*/false);
  }

 private:
  static void permute(const NeighborList& list, const std::vector<double>& from_x,
                      const std::vector<double>& from_y, std::vector<double>& to_x,
                      std::vector<double>& to_y, bool to_run_order) {
    const std::size_t count = from_x.empty() ? 0 : list.run_order.size();
    if (from_x.size() != count || from_y.size() != count) {
      throw std::invalid_argument(
          fmt::format("tangential history of {} pairs for a neighbour list of {} pairs",
                      from_x.size(), list.run_order.size()));
    }
    to_x.resize(count);
    to_y.resize(count);
    for (std::size_t q = 0; q < count; ++q) {
      const std::size_t p = static_cast<std::size_t>(list.run_order[q]);
      if (to_run_order) {
        to_x[q] = from_x[p];
        to_y[q] = from_y[p];
      } else {
        to_x[p] = from_x[q];
        to_y[p] = from_y[q];
      }
    }
  }
};

}  // namespace orowan::kernel
