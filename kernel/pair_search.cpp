#include "pair_search.hpp"

#include <algorithm>
#include <cmath>

namespace orowan::kernel {

CellGrid CellGrid::covering(const Particles& particles, const Box& box, double cutoff) {
  const auto [y_min_it, y_max_it] = std::minmax_element(particles.y.begin(), particles.y.end());
  CellGrid grid;
  grid.length = box.length;
  grid.y_min = *y_min_it;
  grid.row_height = cutoff;
  const int cells_x = std::max(1, static_cast<int>(std::floor(grid.length / cutoff)));
  grid.periodic_columns = cells_x >= 3;
  grid.columns = grid.periodic_columns ? cells_x : 1;
  grid.cell_width = grid.length / grid.columns;
  grid.rows = std::max(1, static_cast<int>(std::floor((*y_max_it - grid.y_min) / cutoff)) + 1);
  return grid;
}

int CellGrid::cell_of(double x, double y) const {
  const int c = static_cast<int>(std::floor(x / cell_width));
  const int column = ((c % columns) + columns) % columns;
  const int row = std::min(rows - 1, static_cast<int>(std::floor((y - y_min) / row_height)));
  return row * columns + column;
}

void CellBins::sort(const CellGrid& grid, const Particles& particles) {
  const std::size_t count = particles.size();
  const double* const px = particles.x.data();
  const double* const py = particles.y.data();
  cell_start.assign(static_cast<std::size_t>(grid.cell_count()) + 1, 0);
  cell_of.resize(count);
  members.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    cell_of[i] = grid.cell_of(px[i], py[i]);
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c + 1 < cell_start.size(); ++c) cell_start[c + 1] += cell_start[c];
  fill.assign(cell_start.begin(), cell_start.end() - 1);
  for (std::size_t i = 0; i < count; ++i) members[fill[cell_of[i]]++] = std::int32_t(i);
  x.resize(count);
  y.resize(count);
  wall.resize(count);
  for (std::size_t m = 0; m < count; ++m) {
    x[m] = px[members[m]];
    y[m] = py[members[m]];
    wall[m] = particles.is_wall(members[m]);
  }
}

namespace {

// The pairs of the members [a_begin, a_end) of one cell with [b_begin, b_end) of another (or of
// the same, own = true: b after a), whose periodic image is `shift` away: the pair vector is
// (x_a - x_b - shift, y_a - y_b). Found pairs are appended at found[count] as cell-order
// positions (a, b) and the image of b; the test is branch-free (every candidate is written, the
// write position advances if it is kept).
void scan_cells(const CellGrid& grid, const CellBins& bins, double cutoff_squared, int a_begin,
                int a_end, int b_begin, int b_end, double shift, bool own,
                std::vector<FoundPair>& found, std::size_t& count) {
  const std::size_t most = static_cast<std::size_t>(a_end - a_begin) *
                           static_cast<std::size_t>(std::max(0, b_end - b_begin));
  if (found.size() < count + most) found.resize(2 * (count + most));
  FoundPair* const out = found.data();
  const double length = grid.length;
  std::size_t found_count = count;
  for (int a = a_begin; a < a_end; ++a) {
    const double xa = bins.x[a], ya = bins.y[a];
    const bool a_is_wall = bins.wall[a] != 0;
    for (int b = own ? a + 1 : b_begin; b < b_end; ++b) {
      const double image =
          grid.periodic_columns ? shift : length * std::round((xa - bins.x[b]) / length);
      const double dx = xa - bins.x[b] - image;
      const double dy = ya - bins.y[b];
      const bool keep = (dx * dx + dy * dy < cutoff_squared) & !(a_is_wall & (bins.wall[b] != 0));
      out[found_count] = {a, b, image};
      found_count += keep ? 1 : 0;
    }
  }
  count = found_count;
}

}  // namespace

std::size_t find_close_pairs(const CellGrid& grid, const CellBins& bins, double cutoff,
                             std::vector<FoundPair>& found) {
  // Half stencil: each pair of cells once (a cell with itself, and with its neighbours E, NE, N,
  // NW; with one column, itself and N, at the minimum image per pair), each pair of particles
  // once.
  const double cutoff_squared = cutoff * cutoff;
  const int rows = grid.rows, columns = grid.columns;
  std::size_t count = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const int cell = r * columns + c;
      const int begin = bins.cell_start[cell], end = bins.cell_start[cell + 1];
      scan_cells(grid, bins, cutoff_squared, begin, end, begin, end, 0.0, /*own=*/true, found,
                 count);
      const auto neighbour = [&](int dr, int dc) {
        const int nr = r + dr, unwrapped = c + dc;
        if (nr >= rows) return;
        const int nc = (unwrapped + columns) % columns;
        // A neighbouring column across the periodic boundary holds its particles at x -+ L.
        const double shift =
            unwrapped < 0 ? -grid.length : (unwrapped >= columns ? grid.length : 0.0);
        const int other = nr * columns + nc;
        scan_cells(grid, bins, cutoff_squared, begin, end, bins.cell_start[other],
                   bins.cell_start[other + 1], shift, /*own=*/false, found, count);
      };
      if (grid.periodic_columns) {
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
  for (std::size_t f = 0; f < count; ++f) {
    const std::int32_t ia = bins.members[found[f].first], ib = bins.members[found[f].second];
    found[f] = ia < ib ? FoundPair{ia, ib, found[f].shift_x} : FoundPair{ib, ia, -found[f].shift_x};
  }
  return count;
}

}  // namespace orowan::kernel
