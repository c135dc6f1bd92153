#include "neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace orowan::kernel {

void NeighborList::build(const Particles& particles, const Box& box) {
  const std::size_t count = particles.size();
  first.clear();
  second.clear();
  shift_x.clear();
  virial_weight.clear();
  group_begin.assign(count + 1, 0);
  x_at_build = particles.x;
  y_at_build = particles.y;

  const double cutoff_squared = cutoff * cutoff;
  const double length = box.length;
  // Cell grid: periodic in x (at least 3 cells, else fall back to a single column scanned
  // with minimum image), open in y over the range actually occupied.
  double y_min = particles.y[0], y_max = particles.y[0];
  for (const double y : particles.y) {
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  const int cells_x = std::max(1, static_cast<int>(std::floor(length / cutoff)));
  const bool use_cells_x = cells_x >= 3;
  const int columns = use_cells_x ? cells_x : 1;
  const double cell_x = length / columns;
  const int rows = std::max(1, static_cast<int>(std::floor((y_max - y_min) / cutoff)) + 1);

  const auto column_of = [&](double x) {
    const int c = static_cast<int>(std::floor(x / cell_x));
    return ((c % columns) + columns) % columns;
  };
  const auto row_of = [&](double y) {
    return std::min(rows - 1, static_cast<int>(std::floor((y - y_min) / cutoff)));
  };

  // Counting sort of particles into cells, keeping index order inside a cell.
  std::vector<std::int32_t> cell_start(static_cast<std::size_t>(columns * rows) + 1, 0);
  std::vector<std::int32_t> cell_of(count);
  for (std::size_t i = 0; i < count; ++i) {
    cell_of[i] = row_of(particles.y[i]) * columns + column_of(particles.x[i]);
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c + 1 < cell_start.size(); ++c) cell_start[c + 1] += cell_start[c];
  std::vector<std::int32_t> cell_members(count);
  {
    std::vector<std::int32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < count; ++i) cell_members[fill[cell_of[i]]++] = std::int32_t(i);
  }

  std::vector<std::int32_t> candidates;
  for (std::size_t i = 0; i < count; ++i) {
    group_begin[i] = static_cast<std::int32_t>(first.size());
    candidates.clear();
    const int ci = cell_of[i] % columns;
    const int ri = cell_of[i] / columns;
    const int column_span = use_cells_x ? 1 : 0;
    for (int dr = -1; dr <= 1; ++dr) {
      const int r = ri + dr;
      if (r < 0 || r >= rows) continue;
      for (int dc = -column_span; dc <= column_span; ++dc) {
        const int c = ((ci + dc) % columns + columns) % columns;
        const int cell = r * columns + c;
        for (int m = cell_start[cell]; m < cell_start[cell + 1]; ++m) {
          const std::int32_t j = cell_members[m];
          if (static_cast<std::size_t>(j) > i) candidates.push_back(j);
        }
      }
    }
    std::sort(candidates.begin(), candidates.end());
    for (const std::int32_t j : candidates) {
      if (particles.is_wall(i) && particles.is_wall(j)) continue;
      const double raw_dx = particles.x[i] - particles.x[j];
      const double shift = length * std::round(raw_dx / length);
      const double dx = raw_dx - shift;
      const double dy = particles.y[i] - particles.y[j];
      if (dx * dx + dy * dy >= cutoff_squared) continue;
      first.push_back(static_cast<std::int32_t>(i));
      second.push_back(j);
      shift_x.push_back(shift);
      virial_weight.push_back(particles.is_mobile(i) && particles.is_mobile(j) ? 1.0 : 0.5);
    }
  }
  group_begin[count] = static_cast<std::int32_t>(first.size());
}

std::int64_t NeighborList::find(std::int32_t i, std::int32_t j) const {
  const auto begin = second.begin() + group_begin[i];
  const auto end = second.begin() + group_begin[i + 1];
  const auto it = std::lower_bound(begin, end, j);
  return (it != end && *it == j) ? it - second.begin() : -1;
}

}  // namespace orowan::kernel
