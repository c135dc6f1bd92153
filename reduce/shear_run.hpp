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
  double time_step = 0.0;          // dt [s]
  double length = 0.0;             // L [m], the period in x
  double height = 0.0;             // H [m], y of the top wall row
  double depth = 0.0;              // d [m], thickness of the layer (the particle diameter)
};

// The recorded series the reducer uses, each of the run's series_length records.
struct ShearSeries {
  std::vector<double> strain;
  std::vector<double> sigma_xx;                   // [Pa], compressive positive
  std::vector<double> sigma_yy;                   // [Pa]
  std::vector<double> sigma_xy;                   // [Pa], from r_x F_y
  std::vector<double> coordination_deficit;       // N (6 - Z)
  std::vector<double> sigma_yx;                   // [Pa], from r_y F_x
  std::vector<double> wall_force_x;               // contact force on the top wall [N]
  std::vector<double> kinetic_energy;             // translational + rotational [J]
  std::vector<double> rotational_kinetic_energy;  // [J]
  std::vector<double> dislocation_count;          // clusters of defects large enough to be cores
  std::vector<double> core_x;  // unwrapped x of the largest cluster [m] (NaN: none)
};

}  // namespace orowan::reduce
