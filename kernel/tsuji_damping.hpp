#pragma once
// Tsuji damping coefficient kappa(e) for Hertzian contacts.
//
// Tsuji, Tanaka & Ishida, Powder Technol. 71 (1992) 239, fitted kappa(e) such that a Hertz
// contact with damping force eta v_n, eta = kappa sqrt(m_eff k_n sqrt(xi)), has restitution e.
// This is the sixth-order polynomial of LAMMPS `damping tsuji` in the generation the study
// used (Debian 12 `lmp`, 29 Sep 2021): it is applied WITHOUT the sqrt(2) factor that later
// LAMMPS versions multiply in. Consequence: the true restitution of a head-on collision is
// higher than the nominal e (e.g. 0.5295 for nominal 0.4, ~0.62 for 0.5; measured in docs/lammps.md
// and in tests/kernel/collision_test.cpp).

namespace orowan::kernel {

// kappa(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6
inline double tsuji_kappa(double restitution) {
  const double e = restitution;
  return 1.2728 +
         e * (-4.2783 + e * (11.087 + e * (-22.348 + e * (27.467 + e * (-18.022 + e * 4.8218)))));
}

}  // namespace orowan::kernel
