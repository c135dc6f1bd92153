#pragma once
// The contact forces of one evaluation split by part and summed per particle (all particles,
// walls included), and the contacts' stored energies: what the energy balance
// (energy_balance.hpp) integrates. Filled by the pair loop's energy mode (pair_loop.hpp).

#include <vector>

namespace orowan::kernel {

struct ContactForceSplit {
  std::vector<double> hertz_x, hertz_y;                               // k_n xi^{3/2} n [N]
  std::vector<double> damping_x, damping_y;                           // -eta v_n n [N]
  std::vector<double> tangential_x, tangential_y, tangential_torque;  // the rest [N], [N m]
  double normal_elastic_energy = 0.0;      // U_n = sum (2/5) k_n xi^{5/2} [J]
  double tangential_elastic_energy = 0.0;  // U_t = sum 1/2 k_t sqrt(xi) |h|^2 [J]
};

}  // namespace orowan::kernel
