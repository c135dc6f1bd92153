#include "neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace orowan::kernel {

void NeighborList::build(const Particles& particles, const Box& box) {
  const std::size_t count = particles.size();
  const std::size_t expected_pairs = first.size();
  first.clear();
  second.clear();
  shift_x.clear();
  virial_weight.clear();
  first.reserve(expected_pairs);
  second.reserve(expected_pairs);
  shift_x.reserve(expected_pairs);
  virial_weight.reserve(expected_pairs);
  group_begin.assign(count + 1, 0);
  x_at_build = particles.x;
  y_at_build = particles.y;
  if (count == 0) {
    index_runs();
    return;
  }

  const double* const x = particles.x.data();
  const double* const y = particles.y.data();
  const double cutoff_squared = cutoff * cutoff;
  const double length = box.length;
  // Cell grid: periodic in x (at least 3 cells, else fall back to a single column scanned
  // with minimum image), open in y over the range actually occupied.
  const auto [y_min_it, y_max_it] = std::minmax_element(particles.y.begin(), particles.y.end());
  const double y_min = *y_min_it, y_max = *y_max_it;
  const int cells_x = std::max(1, static_cast<int>(std::floor(length / cutoff)));
  const bool use_cells_x = cells_x >= 3;
  const int columns = use_cells_x ? cells_x : 1;
  const double cell_x = length / columns;
  const int rows = std::max(1, static_cast<int>(std::floor((y_max - y_min) / cutoff)) + 1);

  const auto column_of = [&](double xi) {
    const int c = static_cast<int>(std::floor(xi / cell_x));
    return ((c % columns) + columns) % columns;
  };
  const auto row_of = [&](double yi) {
    return std::min(rows - 1, static_cast<int>(std::floor((yi - y_min) / cutoff)));
  };

  // Counting sort of particles into cells, keeping index order inside a cell.
  CellScratch& s = scratch_;
  s.cell_start.assign(static_cast<std::size_t>(columns * rows) + 1, 0);
  s.cell_of.resize(count);
  s.cell_members.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    s.cell_of[i] = row_of(y[i]) * columns + column_of(x[i]);
    ++s.cell_start[s.cell_of[i] + 1];
  }
  for (std::size_t c = 0; c + 1 < s.cell_start.size(); ++c) s.cell_start[c + 1] += s.cell_start[c];
  s.fill.assign(s.cell_start.begin(), s.cell_start.end() - 1);
  for (std::size_t i = 0; i < count; ++i) s.cell_members[s.fill[s.cell_of[i]]++] = std::int32_t(i);
  // Positions in cell order, so that scanning a cell reads them contiguously.
  s.cell_x.resize(count);
  s.cell_y.resize(count);
  for (std::size_t m = 0; m < count; ++m) {
    s.cell_x[m] = x[s.cell_members[m]];
    s.cell_y[m] = y[s.cell_members[m]];
  }
  if (s.candidates.size() < count) {
    s.candidates.resize(count);
    s.candidate_shift.resize(count);
  }

  const std::int32_t mobile_begin = static_cast<std::int32_t>(particles.mobile_begin);
  const std::int32_t mobile_end = static_cast<std::int32_t>(particles.mobile_end);
  for (std::size_t i = 0; i < count; ++i) {
    group_begin[i] = static_cast<std::int32_t>(first.size());
    const std::int32_t self = static_cast<std::int32_t>(i);
    const int ci = s.cell_of[i] % columns;
    const int ri = s.cell_of[i] / columns;
    const bool i_is_wall = particles.is_wall(i);
    // Accepted neighbours j > i of i, found branch-free (the tests mispredict half the time):
    // every candidate is written, the write position advances only when it is accepted.
    std::size_t accepted = 0;
    const auto scan = [&](int begin, int end, double shift) {
      const double xi = x[i] - shift, yi = y[i];
      for (int m = begin; m < end; ++m) {
        const std::int32_t j = s.cell_members[m];
        const double dx = xi - s.cell_x[m];
        const double dy = yi - s.cell_y[m];
        const bool wall_pair = i_is_wall & ((j < mobile_begin) | (j >= mobile_end));
        const bool keep = (j > self) & (dx * dx + dy * dy < cutoff_squared) & !wall_pair;
        s.candidates[accepted] = j;
        s.candidate_shift[accepted] = shift;
        accepted += keep ? 1 : 0;
      }
    };
    for (int r = std::max(0, ri - 1); r <= std::min(rows - 1, ri + 1); ++r) {
      const std::int32_t* const row_start = s.cell_start.data() + r * columns;
      if (!use_cells_x) {
        // One column: every particle of the row, at its minimum image.
        for (int m = row_start[0]; m < row_start[1]; ++m) {
          scan(m, m + 1, length * std::round((x[i] - s.cell_x[m]) / length));
        }
      } else if (ci >= 1 && ci + 1 < columns) {
        // Columns ci-1, ci, ci+1 are consecutive cells: one contiguous range, no image.
        scan(row_start[ci - 1], row_start[ci + 2], 0.0);
      } else {
        // A neighbouring column across the periodic boundary holds j at x_j -+ L (x in [0, L)).
        for (int dc = -1; dc <= 1; ++dc) {
          const int unwrapped = ci + dc;
          const int c = (unwrapped + columns) % columns;
          const double shift = unwrapped < 0 ? -length : (unwrapped >= columns ? length : 0.0);
          scan(row_start[c], row_start[c + 1], shift);
        }
      }
    }
    // Insertion sort by j of the few accepted neighbours (cells are visited out of index order).
    for (std::size_t a = 1; a < accepted; ++a) {
      const std::int32_t j = s.candidates[a];
      const double shift = s.candidate_shift[a];
      std::size_t b = a;
      for (; b > 0 && s.candidates[b - 1] > j; --b) {
        s.candidates[b] = s.candidates[b - 1];
        s.candidate_shift[b] = s.candidate_shift[b - 1];
      }
      s.candidates[b] = j;
      s.candidate_shift[b] = shift;
    }
    for (std::size_t a = 0; a < accepted; ++a) {
      const std::int32_t j = s.candidates[a];
      first.push_back(self);
      second.push_back(j);
      shift_x.push_back(s.candidate_shift[a]);
      virial_weight.push_back(
          particles.is_mobile(i) && particles.is_mobile(static_cast<std::size_t>(j)) ? 1.0 : 0.5);
    }
  }
  group_begin[count] = static_cast<std::int32_t>(first.size());
  index_runs();
}

void NeighborList::index_runs() {
  // Pairs are visited in list order (by i, then j). A pair (i, j) extends the run that holds
  // (i - 1, j - 1) with the same image and weight, if i - 1 had such a pair; else it starts a
  // run. The open runs of the previous i are few (its 3-ish pairs), so they are searched
  // linearly.
  runs.clear();
  std::vector<OpenRun>& previous = scratch_.open_previous;
  std::vector<OpenRun>& current = scratch_.open_current;
  previous.clear();
  current.clear();
  std::vector<std::size_t>& run_of_pair = scratch_.run_of_pair;
  run_of_pair.resize(first.size());
  std::int64_t current_i = -2;
  for (std::size_t p = 0; p < first.size(); ++p) {
    const std::int64_t i = first[p], offset = second[p] - first[p];
    if (i != current_i) {
      previous.swap(current);
      if (i != current_i + 1) previous.clear();
      current.clear();
      current_i = i;
    }
    std::size_t run = runs.size();
    for (const OpenRun& open : previous) {
      if (open.offset == offset && open.shift_x == shift_x[p] &&
          open.virial_weight == virial_weight[p]) {
        run = open.run;
      }
    }
    if (run == runs.size()) {
      runs.push_back({i, second[p], 0, 0, shift_x[p], virial_weight[p]});
    }
    ++runs[run].length;
    current.push_back({offset, shift_x[p], virial_weight[p], run});
    run_of_pair[p] = run;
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

std::int64_t NeighborList::find(std::int64_t i, std::int64_t j) const {
  const auto begin = second.begin() + group_begin[i];
  const auto end = second.begin() + group_begin[i + 1];
  const auto it = std::lower_bound(begin, end, j);
  return (it != end && *it == j) ? it - second.begin() : -1;
}

}  // namespace orowan::kernel
