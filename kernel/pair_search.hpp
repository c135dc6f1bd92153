#pragma once
// The search for close pairs of NeighborList::build: the particles binned into cells of side
// >= the cutoff, then a half stencil of cells scanned for the pairs closer than the cutoff.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "box.hpp"
#include "particles.hpp"

namespace orowan::kernel {

// The cell grid: periodic in x (at least 3 columns, else one column scanned with the minimum
// image per pair), open in y over the range the particles occupy, cells at least `cutoff` wide
// and high.
struct CellGrid {
  int columns = 1, rows = 1;
  bool periodic_columns = false;  // >= 3 columns: neighbours across x = 0, L are images
  double length = 0.0;            // box length L [m]
  double cell_width = 0.0;        // L / columns [m]
  double row_height = 0.0;        // the cutoff [m]
  double y_min = 0.0;             // lowest particle [m]

  // The grid over `particles` (at least one) for pairs closer than `cutoff`.
  static CellGrid covering(const Particles& particles, const Box& box, double cutoff);
  int cell_count() const { return columns * rows; }
  int cell_of(double x, double y) const;
};

// The particles sorted into the cells of a grid (counting sort, index order inside a cell),
// with their positions and wall flags in that order, so that scanning a cell reads them
// contiguously. Kept from build to build to avoid reallocating.
struct CellBins {
  std::vector<std::int32_t> cell_start;  // cell c holds positions [cell_start[c], cell_start[c+1])
  std::vector<std::int32_t> members;     // the particle at each position
  std::vector<double> x, y;              // its position [m]
  std::vector<std::uint8_t> wall;        // 1 for a wall particle
  std::vector<std::int32_t> cell_of, fill;  // work arrays of the sort

  void sort(const CellGrid& grid, const Particles& particles);
};

// A pair found: particles first < second and the periodic image of second, dx = x_first -
// x_second - shift_x.
struct FoundPair {
  std::int32_t first, second;
  double shift_x;
};

// Every pair closer than `cutoff` that is not two wall particles, once, into found[0 .. count);
// returns count (`found` grows as needed and may be longer).
std::size_t find_close_pairs(const CellGrid& grid, const CellBins& bins, double cutoff,
                             std::vector<FoundPair>& found);

}  // namespace orowan::kernel
