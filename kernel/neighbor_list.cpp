#include "neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace orowan::kernel {

// Bin, search the half stencil (pair_search.hpp), sort into list order, weigh, index the runs.
void NeighborList::build(const Particles& particles, const Box& box) {
  const std::size_t count = particles.size();
  x_at_build = particles.x;
  y_at_build = particles.y;
  std::size_t found_count = 0;
  if (count > 0) {
    const CellGrid grid = CellGrid::covering(particles, box, cutoff);
    scratch_.bins.sort(grid, particles);
    found_count = find_close_pairs(grid, scratch_.bins, cutoff, scratch_.found);
  }
  sort_into_list_order(scratch_.found, found_count, count);
  assign_virial_weights(particles);
  index_runs();
}

// The found pairs into list order: counting sort by i, then each group (a few pairs) by j.
void NeighborList::sort_into_list_order(const std::vector<FoundPair>& found,
                                        std::size_t found_count, std::size_t particle_count) {
  group_begin.assign(particle_count + 1, 0);
  for (std::size_t f = 0; f < found_count; ++f) ++group_begin[found[f].first + 1];
  for (std::size_t i = 0; i < particle_count; ++i) group_begin[i + 1] += group_begin[i];
  first.resize(found_count);
  second.resize(found_count);
  shift_x.resize(found_count);
  std::vector<std::int32_t>& fill = scratch_.fill;
  fill.assign(group_begin.begin(), group_begin.end() - 1);
  for (std::size_t f = 0; f < found_count; ++f) {
    const std::size_t p = static_cast<std::size_t>(fill[found[f].first]++);
    first[p] = found[f].first;
    second[p] = found[f].second;
    shift_x[p] = found[f].shift_x;
  }
  for (std::size_t i = 0; i < particle_count; ++i) {
    for (std::int32_t p = group_begin[i] + 1; p < group_begin[i + 1]; ++p) {
      const std::int32_t j = second[p];
      const double shift = shift_x[p];
      std::int32_t q = p;
      for (; q > group_begin[i] && second[q - 1] > j; --q) {
        second[q] = second[q - 1];
        shift_x[q] = shift_x[q - 1];
      }
      second[q] = j;
      shift_x[q] = shift;
    }
  }
}

// 1 for a pair of two mobile particles, 1/2 for a mobile-wall pair (wall-wall pairs are not
// listed).
void NeighborList::assign_virial_weights(const Particles& particles) {
  virial_weight.resize(first.size());
  for (std::size_t p = 0; p < first.size(); ++p) {
    virial_weight[p] = particles.is_mobile(static_cast<std::size_t>(first[p])) &&
                               particles.is_mobile(static_cast<std::size_t>(second[p]))
                           ? 1.0
                           : 0.5;
  }
}

void NeighborList::index_runs() {
  // A pair (i, j) extends the run that holds (i - 1, j - 1) if that pair is listed with the same
  // image and weight, else it starts a run. Both groups are sorted by j: one merge walk each.
  runs.clear();
  std::vector<std::size_t>& run_of_pair = scratch_.run_of_pair;
  run_of_pair.resize(first.size());
  const std::size_t groups = group_begin.empty() ? 0 : group_begin.size() - 1;
  for (std::size_t i = 0; i < groups; ++i) {
    std::int64_t q = i > 0 ? group_begin[i - 1] : 0;
    const std::int64_t q_end = i > 0 ? group_begin[i] : 0;
    for (std::int64_t p = group_begin[i]; p < group_begin[i + 1]; ++p) {
      while (q < q_end && second[q] < second[p] - 1) ++q;
      if (q < q_end && second[q] == second[p] - 1 && shift_x[q] == shift_x[p] &&
          virial_weight[q] == virial_weight[p]) {
        run_of_pair[p] = run_of_pair[q];
      } else {
        run_of_pair[p] = runs.size();
        runs.push_back({first[p], second[p], 0, 0, shift_x[p], virial_weight[p]});
      }
      ++runs[run_of_pair[p]].length;
    }
  }
  std::int64_t begin = 0;
  for (Run& run : runs) {
    run.begin = begin;
    begin += run.length;
  }
  // Pair p is the (i - run.first)-th pair of its run.
  run_order.resize(first.size());
  for (std::size_t p = 0; p < first.size(); ++p) {
    const Run& run = runs[run_of_pair[p]];
    run_order[static_cast<std::size_t>(run.begin + (first[p] - run.first))] =
        static_cast<std::int64_t>(p);
  }
}

std::int64_t NeighborList::find(std::int32_t i, std::int32_t j) const {
  const auto begin = second.begin() + group_begin[i];
  const auto end = second.begin() + group_begin[i + 1];
  const auto it = std::lower_bound(begin, end, j);
  return (it != end && *it == j) ? it - second.begin() : -1;
}

}  // namespace orowan::kernel
