#pragma once
// One shear run as the store describes it (docs/store.md, /results/runs and /results/series):
// the parameters and derived lengths of its run-table row and its recorded series.

#include <cstddef>
#include <string>
#include <vector>

#include "store/recorded_series.hpp"

namespace orowan::reduce {

struct ShearRun {
  std::string id;                  // stable run identity (16 hex digits)
  std::size_t run_row = 0;         // row in /results/runs
  std::size_t shear_row = 0;       // row in /results/series/* (run row - relaxation count)
  int cells_x = 0;                 // N_x
  int rows = 0;                    // N_y
  double alpha = 0.0;              // overlap of nearest neighbours in units of d
  double shear_rate = 0.0;         // [1/s]
  double friction = 0.0;           // mu_p
  double restitution = 0.0;        // nominal e (LAMMPS tsuji)
  double lattice_spacing = 0.0;    // b [m]
  double dislocation_speed = 0.0;  // v_d = L H shear_rate / b [m/s]
  double sound_speed = 0.0;        // v_s = sqrt(E sqrt(alpha) / rho) [m/s]
  long mobile_count = 0;           // N
  double time_step = 0.0;          // dt [s]
  double length = 0.0;             // L [m], the period in x
  double height = 0.0;             // H [m], y of the top wall row
  double depth = 0.0;              // d [m], thickness of the layer (the particle diameter)
};

// The recorded series of a shear run: store/recorded_series.hpp, each of the run's
// series_length records (the store reader fills every observable; NaN where an older store
// lacks one).
using store::RecordedSeries;

}  // namespace orowan::reduce
