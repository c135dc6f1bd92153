#include "neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace orowan::kernel {

void NeighborList::build(const Particles& particles, const Box& box) {
  const std::size_t count = particles.size();
  group_begin.assign(count + 1, 0);
  x_at_build = particles.x;
  y_at_build = particles.y;
  if (count == 0) {
    first.clear();
    second.clear();
    shift_x.clear();
    virial_weight.clear();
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

  // Half stencil: each pair of cells once (a cell with itself, and with its neighbours E, NE, N,
  // NW; with one column, itself and N, at the minimum image per pair), each pair of particles
  // once. Found pairs go to s.found as cell-order positions (a, b) and the image of b; the test
  // is branch-free (every candidate is written, the write position advances if it is kept).
  s.cell_wall.resize(count);
  for (std::size_t m = 0; m < count; ++m) s.cell_wall[m] = particles.is_wall(s.cell_members[m]);
  std::vector<FoundPair>& found = s.found;
  std::size_t found_count = 0;
  // Pairs of the members [a_begin, a_end) of one cell with [b_begin, b_end) of another (or of
  // the same, own = true: b after a), whose periodic image is `shift` away: the pair vector is
  // (x_a - x_b - shift, y_a - y_b).
  const auto scan = [&](int a_begin, int a_end, int b_begin, int b_end, double shift, bool own) {
    const std::size_t most = static_cast<std::size_t>(a_end - a_begin) *
                             static_cast<std::size_t>(std::max(0, b_end - b_begin));
    if (found.size() < found_count + most) found.resize(2 * (found_count + most));
    FoundPair* const out = found.data();
    for (int a = a_begin; a < a_end; ++a) {
      const double xa = s.cell_x[a], ya = s.cell_y[a];
      const bool a_is_wall = s.cell_wall[a] != 0;
      for (int b = own ? a + 1 : b_begin; b < b_end; ++b) {
        const double image = use_cells_x ? shift : length * std::round((xa - s.cell_x[b]) / length);
        const double dx = xa - s.cell_x[b] - image;
        const double dy = ya - s.cell_y[b];
        const bool keep =
            (dx * dx + dy * dy < cutoff_squared) & !(a_is_wall & (s.cell_wall[b] != 0));
        out[found_count] = {a, b, image};
        found_count += keep ? 1 : 0;
      }
    }
  };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const int cell = r * columns + c;
      const int begin = s.cell_start[cell], end = s.cell_start[cell + 1];
      scan(begin, end, begin, end, 0.0, /*own=*/true);
      const auto neighbour = [&](int dr, int dc) {
        const int nr = r + dr, unwrapped = c + dc;
        if (nr >= rows) return;
        const int nc = (unwrapped + columns) % columns;
        // A neighbouring column across the periodic boundary holds its particles at x -+ L.
        const double shift = unwrapped < 0 ? -length : (unwrapped >= columns ? length : 0.0);
        const int other = nr * columns + nc;
        scan(begin, end, s.cell_start[other], s.cell_start[other + 1], shift, /*own=*/false);
      };
      if (use_cells_x) {
        neighbour(0, 1);
        neighbour(1, -1);
        neighbour(1, 0);
        neighbour(1, 1);
      } else {
        neighbour(1, 0);
      }
    }
  }
  // As particle indices, i < j (the image changes sign with the order).
  for (std::size_t f = 0; f < found_count; ++f) {
    const std::int32_t ia = s.cell_members[found[f].first], ib = s.cell_members[found[f].second];
    found[f] = ia < ib ? FoundPair{ia, ib, found[f].shift_x} : FoundPair{ib, ia, -found[f].shift_x};
  }

  // Into list order: counting sort by i, then each group (a few pairs) by j.
  for (std::size_t f = 0; f < found_count; ++f) ++group_begin[found[f].first + 1];
  for (std::size_t i = 0; i < count; ++i) group_begin[i + 1] += group_begin[i];
  first.resize(found_count);
  second.resize(found_count);
  shift_x.resize(found_count);
  virial_weight.resize(found_count);
  s.fill.assign(group_begin.begin(), group_begin.end() - 1);
  for (std::size_t f = 0; f < found_count; ++f) {
    const std::size_t p = static_cast<std::size_t>(s.fill[found[f].first]++);
    first[p] = found[f].first;
    second[p] = found[f].second;
    shift_x[p] = found[f].shift_x;
  }
  for (std::size_t i = 0; i < count; ++i) {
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
  for (std::size_t p = 0; p < found_count; ++p) {
    virial_weight[p] = particles.is_mobile(static_cast<std::size_t>(first[p])) &&
                               particles.is_mobile(static_cast<std::size_t>(second[p]))
                           ? 1.0
                           : 0.5;
  }
  index_runs();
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
