#pragma once
// One shear run as the store describes it (docs/store.md, /results/runs and /results/series):
// the parameters and derived lengths of its run-table row and its recorded series.

#include <cstddef>
#include <string>
#include <vector>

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
};

// The recorded series the reducer uses, each of the run's series_length records.
struct ShearSeries {
  std::vector<double> strain;
  std::vector<double> sigma_xx;              // [Pa], compressive positive
  std::vector<double> sigma_yy;              // [Pa]
  std::vector<double> sigma_xy;              // [Pa], from r_x F_y
  std::vector<double> coordination_deficit;  // N (6 - Z)
};

}  // namespace orowan::reduce
